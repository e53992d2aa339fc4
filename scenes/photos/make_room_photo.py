#!/usr/bin/env python3
"""The treatment-room photo of scenes/setup_validation.yaml: a synthetic, not a patient.

The analytic pelvis's front seen by the room camera of that scene (camera.planar 'room':
256 x 256 pixels, focal 405 px, 600 mm in front of the isocentre at the prostate centre
(0, -43, -48) mm): skin with soft shading, the tattoo the therapist set up to -- placed 10 mm
to the patient's left and 8 mm superior of where the plan's isocentre meets the skin, a setup
error -- and the room's green lasers crossing on the tattoo. Standard library only:
    python3 scenes/photos/make_room_photo.py scenes/photos/room_front.png
"""
import math
import random
import struct
import sys
import zlib

SIZE = 256
FOCAL = 405.0
CENTRE = (SIZE - 1) / 2.0
CAMERA_Y, ISOCENTRE_Z = -600.0, -48.0


def pixel_of(x, y, z):
    depth = y - CAMERA_Y
    return CENTRE + FOCAL * x / depth, CENTRE - FOCAL * (z - ISOCENTRE_Z) / depth


def skin_y(x):  # the body's anterior surface: an ellipse 340 x 250 mm
    return -125.0 * math.sqrt(max(0.0, 1.0 - (x / 170.0) ** 2))


def main(path):
    rng = random.Random(7)
    tattoo = (10.0, skin_y(10.0), -40.0)
    tx, ty = pixel_of(*tattoo)
    rows = []
    for j in range(SIZE):
        row = bytearray()
        for i in range(SIZE):
            shade = 0.92 - 0.25 * ((i - CENTRE) / SIZE) ** 2 * 4 + rng.uniform(-0.02, 0.02)
            r, g, b = 0.86 * shade, 0.68 * shade, 0.58 * shade
            if abs(j - ty) < 0.7 or abs(i - tx) < 0.7:  # the lasers
                r, g, b = 0.25, 0.95, 0.35
            if (i - tx) ** 2 + (j - ty) ** 2 <= 2.6 ** 2:  # the tattoo
                r, g, b = 0.12, 0.12, 0.22
            row += bytes(int(max(0.0, min(1.0, c)) * 255 + 0.5) for c in (r, g, b))
        rows.append(b"\x00" + bytes(row))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)
    print(f"{path}: tattoo at pixel ({tx:.1f}, {ty:.1f}), world {tattoo}")


if __name__ == "__main__":
    main(sys.argv[1])
