#!/usr/bin/python3
"""MeshStudio driven with real X events, as a person uses it (on an Xvfb of its own, no window manager).

QTest's synthetic events never pass through the X server; this test does. It starts MeshStudio on
the demo data, takes a screenshot of the X screen (xwd), finds the pink cut of the axial view in its
pixels, presses key 5 (simple deformation), clicks on the cut's rightmost point and right-drags it
outwards with xdotool; the cut on the next screenshot must have followed the mouse. Then ctrl+shift+s
(File > Save Mesh), the path typed into the file dialog, ctrl+q. The saved mesh is checked by code of
this script's own, not the project's: it moved, and it is closed, manifold, consistently oriented and
finite; `meshseg info` reports no self-intersection.

usage: xdotool_smoke.py MESHSTUDIO MESHSEG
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


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == "v":
                vertices.append([float(p) for p in parts[1:4]])
            elif parts and parts[0] == "f":
                faces.append([int(p.split("/")[0]) - 1 for p in parts[1:4]])
    return np.array(vertices), np.array(faces)


def check_closed_manifold(vertices, faces):
    if not np.isfinite(vertices).all():
        raise SystemExit("the saved mesh has non-finite coordinates")
    directed = {}
    for a, b, c in faces:
        for e in ((a, b), (b, c), (c, a)):
            directed[e] = directed.get(e, 0) + 1
    if any(n != 1 for n in directed.values()):
        raise SystemExit("a directed edge is used twice: not manifold or not consistently oriented")
    if any((b, a) not in directed for a, b in directed):
        raise SystemExit("an edge has one face only: the mesh is open")


def focus(name):
    """X's input focus onto the window of that name (no window manager gives it to new windows)."""
    window = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--name", name],
                            check=True, capture_output=True, text=True, timeout=60).stdout.split()[0]
    xdotool("windowfocus", "--sync", window)
    return window


def start_x_server():
    """An Xvfb of this test's own (no window manager): -displayfd hands back a free display number,
    so that tests run in parallel never share a server."""
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1600x1000x24", "-nolisten", "tcp"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as pipe:
        number = pipe.readline().strip()
    if not number:
        server.kill()
        raise SystemExit("Xvfb did not start")
    os.environ["DISPLAY"] = ":" + number
    return server


def main():
    meshstudio, meshseg = sys.argv[1:3]
    server = start_x_server()
    try:
        run(meshstudio, meshseg)
    finally:
        server.terminate()
        server.wait(timeout=30)


def run(meshstudio, meshseg):
    demo = tempfile.mkdtemp(prefix="meshseg-xdotool-")
    saved = os.path.join(demo, "dragged.obj")
    env = dict(os.environ, XDG_RUNTIME_DIR=tempfile.mkdtemp(prefix="xdg-"))
    studio = subprocess.Popen([meshstudio, "--demo", "--demo-data", demo, "--size", "1400x900"], env=env)
    try:
        window = focus("MeshStudio")
        xdotool("windowmove", window, 0, 0)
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
        xdotool("key", "ctrl+shift+s")  # File > Save Mesh
        focus("Save Mesh")
        xdotool("type", "--delay", "20", saved)
        xdotool("key", "Return")
        deadline = time.time() + 30
        while not os.path.exists(saved) and time.time() < deadline:
            time.sleep(0.2)
        time.sleep(1.0)
        focus("MeshStudio")
        xdotool("key", "ctrl+q")
        studio.wait(timeout=30)
        if studio.returncode != 0:
            raise SystemExit(f"MeshStudio ended with {studio.returncode}")
    finally:
        if studio.poll() is None:
            studio.terminate()
            studio.wait(timeout=30)
    if not os.path.exists(saved):
        raise SystemExit("the mesh was not saved through File > Save Mesh")
    vertices, faces = read_obj(saved)
    start, start_faces = read_obj(os.path.join(demo, "mr_brain_start_sphere.obj"))
    if len(vertices) != len(start) or not np.array_equal(faces, start_faces):
        raise SystemExit("the saved mesh does not have the start sphere's topology")
    moved = float(np.linalg.norm(vertices - start, axis=1).max())
    print(f"saved {len(vertices)} vertices, {len(faces)} faces; the largest move is {moved:.2f} mm")
    if moved < 0.5:
        raise SystemExit("the saved mesh did not move")
    check_closed_manifold(vertices, faces)
    info = subprocess.run([meshseg, "info", saved], check=True, capture_output=True, text=True).stdout
    print(info)
    if "self-intersections: 0" not in info:
        raise SystemExit("meshseg info reports self-intersections")
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
