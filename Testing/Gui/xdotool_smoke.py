#!/usr/bin/python3
"""MeshStudio driven with real X events, as a person uses it (run under xvfb-run, no window manager).

QTest's synthetic events never pass through the X server; this test does. It starts MeshStudio on
the demo data, takes a screenshot of the X screen (xwd), finds the pink cut of the axial view in its
pixels, presses key 5 (simple deformation), clicks on the cut's rightmost point and right-drags it
outwards with xdotool; the cut on the next screenshot must have followed the mouse.

usage: xdotool_smoke.py MESHSTUDIO
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy import ndimage

PINK = np.array([255, 77, 191])  # the cut of the current slice (qMeshSegSliceCutEditor::CurrentCutColour)


def xdotool(*args):
    subprocess.run(["xdotool", *map(str, args)], check=True)


def screenshot():
    """The X screen as an (h, w, 3) uint8 array, read from xwd's format."""
    data = subprocess.run(["xwd", "-root", "-silent"], check=True, capture_output=True).stdout
    header = np.frombuffer(data[:100], dtype=">u4")
    header_size, width, height = int(header[0]), int(header[4]), int(header[5])
    bits_per_pixel, bytes_per_line, ncolors = int(header[11]), int(header[12]), int(header[19])
    if bits_per_pixel not in (24, 32):
        raise SystemExit(f"unexpected xwd pixel size {bits_per_pixel} bits")
    step = bits_per_pixel // 8
    pixels = np.frombuffer(data[header_size + 12 * ncolors:], dtype=np.uint8)[: height * bytes_per_line]
    pixels = pixels.reshape(height, bytes_per_line)[:, : step * width].reshape(height, width, step)
    return pixels[:, :, [2, 1, 0]]  # BGR(X), least significant byte first


def axial_cut(image):
    """The axial view's pink ring: of the pink outlines (the 3D mesh and the colour button are
    solid, the cuts are rings), the one nearest the screen's top left."""
    pink = (np.abs(image.astype(int) - PINK) <= 40).all(axis=2)
    labels, count = ndimage.label(pink, structure=np.ones((3, 3)))
    rings = []
    for index, box in enumerate(ndimage.find_objects(labels), start=1):
        size = int((labels[box] == index).sum())
        area = (box[0].stop - box[0].start) * (box[1].stop - box[1].start)
        if size >= 40 and size < 0.5 * area:
            rings.append((box[0].start + box[1].start, index, box))
    if not rings:
        raise LookupError(f"no pink cut on the screen ({count} pink regions)")
    _, index, box = min(rings)
    ys, xs = np.nonzero(labels == index)
    right = int(np.argmax(xs))
    return int(xs[right]), int(ys[right]), box


def main():
    meshstudio = sys.argv[1]
    demo = tempfile.mkdtemp(prefix="meshseg-xdotool-")
    env = dict(os.environ, XDG_RUNTIME_DIR=tempfile.mkdtemp(prefix="xdg-"))
    studio = subprocess.Popen([meshstudio, "--demo", "--demo-data", demo, "--size", "1400x900"], env=env)
    try:
        window = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--name", "MeshStudio"],
                                check=True, capture_output=True, text=True, timeout=120).stdout.split()[0]
        xdotool("windowmove", window, 0, 0)
        xdotool("windowfocus", "--sync", window)  # no window manager: the keyboard goes where X's focus is
        # Wait until the demo data is written and opened and the views show the cut.
        deadline = time.time() + 90
        while True:
            time.sleep(1.0)
            before = screenshot()
            try:
                x, y, box = axial_cut(before)
                break
            except LookupError:
                if time.time() > deadline:
                    raise SystemExit("no pink cut on the screen after 90 s")
        time.sleep(1.0)
        before = screenshot()
        x, y, box = axial_cut(before)
        print(f"the axial cut's rightmost point is at pixel ({x}, {y}); ring {box}")
        xdotool("mousemove", x - 2, y)
        xdotool("key", "5")  # simple deformation
        time.sleep(0.3)
        xdotool("click", 1)  # the deformation centre: the cut point nearest the click
        time.sleep(0.5)
        xdotool("mousedown", 3)
        for dx in range(3, 31, 3):
            xdotool("mousemove", x - 2 + dx, y)
            time.sleep(0.05)
        xdotool("mouseup", 3)
        time.sleep(1.5)
        after = screenshot()
        x_after, _, box_after = axial_cut(after)
        print(f"after the drag the cut's rightmost point is at x = {x_after}; ring {box_after}")
        if x_after - x < 10:
            raise SystemExit(f"the drag did not move the cut: {x} -> {x_after}")
        if studio.poll() is not None:
            raise SystemExit(f"MeshStudio ended during the drag ({studio.returncode})")
    finally:
        if studio.poll() is None:
            studio.terminate()
            studio.wait(timeout=30)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
