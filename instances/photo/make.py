#!/usr/bin/python3
"""Makes instances/photo: chessboard photos, a photo of the board on the
table and a photo of four objects, rendered by graspack's povray engine
through one camera with lens distortion (k1 -0.08, k2 0.02). The boards are
stored as JPEG (quality 92, Pillow), as a camera gives them.

    instances/photo/make.py GRASPACK_BINARY

The table board's canonical corner (beside a black corner square; see
graspack calibrate --help) lies at the table's origin, its rows along +x, so
the calibration's table frame is the scene's.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

from PIL import Image

GP = sys.argv[1]
HERE = os.path.dirname(os.path.abspath(__file__))
LENS = {"k1": -0.08, "k2": 0.02}
BOARD = [{"shape": "rectangle", "width_mm": 240, "height_mm": 180, "material": "paper", "thickness_mm": 0.3},
         {"shape": "rectangle", "width_mm": 200, "height_mm": 140, "material": "chessboard", "square_mm": 20, "thickness_mm": 0.3}]
# (name, seed, tilt rad, yaw rad, height mm, look-at offset x, y mm): straight-on and tilted views, and views
# that put the board in the image's corners, where the distortion is strongest.
VIEWS = [("b0", 1, 0.30, 0.0, 480, 0, 0), ("b1", 2, 0.35, 1.2, 520, 0, 0), ("b2", 3, 0.40, 2.4, 520, 0, 0),
         ("b3", 4, 0.30, 3.6, 560, 0, 0), ("b4", 5, 0.45, 4.8, 560, 0, 0), ("b5", 6, 0.25, 5.6, 500, 0, 0),
         ("b6", 7, 0.38, 0.6, 600, 0, 0), ("b7", 8, 0.33, 3.0, 500, 0, 0),
         ("c0", 11, 0.15, 0.3, 620, 110, 70), ("c1", 12, 0.2, 2.0, 640, -110, 80), ("c2", 13, 0.15, 3.5, 620, -100, -80),
         ("c3", 14, 0.2, 5.0, 640, 110, -70), ("c4", 15, 0.1, 1.0, 600, 0, 110), ("c5", 16, 0.1, 4.0, 600, 0, -110),
         ("d0", 31, 0.7, 0.5, 420, 0, 0), ("d1", 32, 0.75, 2.0, 420, 0, 0), ("d2", 33, 0.7, 3.6, 420, 0, 0),
         ("d3", 34, 0.75, 5.2, 420, 0, 0)]
OBJECTS = [{"shape": "remote_control", "x_mm": -90, "y_mm": 40, "theta": 0.4},
           {"shape": "box", "x_mm": 60, "y_mm": 60, "theta": -0.3, "material": "metal"},
           {"shape": "rattle", "x_mm": -60, "y_mm": -60, "theta": 1.1, "material": "paper"},
           {"shape": "music_player", "x_mm": 100, "y_mm": -50, "theta": 2.0}]


def render(scene, out, tmp):
    subprocess.run([GP, "render", "--scene", json.dumps(scene), "--out", out, "--truth", os.path.join(tmp, "truth.json"),
                    "--force"], check=True, stdout=subprocess.DEVNULL)


with tempfile.TemporaryDirectory() as tmp:
    os.makedirs(os.path.join(HERE, "boards"), exist_ok=True)
    for name, seed, tilt, yaw, h, ox, oy in VIEWS:
        d = h * math.tan(tilt)  # the camera looks at (ox, oy)
        cam = dict(LENS, height_mm=h, tilt=tilt, yaw=yaw, x_mm=-d * math.sin(yaw) + ox, y_mm=d * math.cos(yaw) + oy)
        png = os.path.join(tmp, name + ".png")
        render({"seed": seed, "render": {"engine": "povray", "noise": 1.5}, "camera": cam, "objects": BOARD}, png, tmp)
        Image.open(png).convert("RGB").save(os.path.join(HERE, "boards", name + ".jpg"), quality=92)
    on_table = [dict(o, x_mm=80, y_mm=50) for o in BOARD]
    render({"seed": 20, "render": {"engine": "povray", "noise": 1.5}, "camera": dict(LENS), "objects": on_table},
           os.path.join(HERE, "table.png"), tmp)
    scene = {"seed": 40, "render": {"engine": "povray", "noise": 2}, "camera": dict(LENS), "objects": OBJECTS}
    with open(os.path.join(HERE, "scene.json"), "w", encoding="utf-8") as f:
        json.dump(scene, f, indent=1)
    render(scene, os.path.join(HERE, "photo.png"), tmp)
