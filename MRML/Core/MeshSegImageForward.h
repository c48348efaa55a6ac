#pragma once
// Forward declaration of the image type the algorithms use, so that headers can name it without
// pulling ITK's image headers into every translation unit (they compile slowly).

#include <itkSmartPointer.h>

namespace itk {
template <typename TPixel, unsigned int VImageDimension> class Image;
}

namespace meshseg {
using FloatImage3 = itk::Image<float, 3>;
using FloatImage3Pointer = itk::SmartPointer<FloatImage3>;
} // namespace meshseg
