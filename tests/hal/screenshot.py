# A screenshot of an Xvfb screen (tests/hal/ros_test.cpp's rviz test): Xvfb -fbdir keeps the
# screen as an XWD file; this writes it as PNG (Debian's python3-pil) and counts, right of the
# left 40 % (rviz's docks), the pixels of the Trisk's dark paint (its visual geometry, lit) and of
# strongly red, green or blue colour (the object schemas' markers).
#   screenshot.py SCREEN_XWD OUT.png   → "size W H", "paint N", "markers N", "colours N"
import struct
import sys

from PIL import Image

data = open(sys.argv[1], "rb").read()
header = struct.unpack(">25I", data[:100])
header_size, width, height, bytes_per_line, ncolors = (
    header[0], header[4], header[5], header[12], header[19])
start = header_size + ncolors * 12
image = Image.frombuffer("RGBX", (width, height), data[start:start + bytes_per_line * height],
                         "raw", "BGRX", bytes_per_line, 1).convert("RGB")
image.save(sys.argv[2])
paint = markers = 0
pixels = image.load()
for y in range(height):
    for x in range(int(width * 0.4), width):
        r, g, b = pixels[x, y]
        if r >= g >= b and 3 <= r - b <= 30 and 25 < r < 150:
            paint += 1
        top = max(r, g, b)
        if top > 80 and top > 1.6 * (r + g + b - top) / 2:
            markers += 1
print("size", width, height)
print("paint", paint)
print("markers", markers)
print("colours", len(set(image.getdata())))
