// The interface's classes are abstract; this file gives their meta-objects (moc) one home.
#include "qMeshStudioModuleInterface.h"
