#!/usr/bin/env python3
"""Reads the Xvfb screen (an XWD file, as tests/window/screen_test_helpers.sh does) in the ways a
test needs to find widgets and compare parts of the picture, faster than a pixel at a time:

  runs SCREEN column X Y0 Y1          each run of one colour down column X: "FIRST LAST RRGGBB"
  runs SCREEN row Y X0 X1             the same along row Y
  rows SCREEN X0 Y0 X1 Y1 RRGGBB...  each run of rows of the rectangle in which some pixel has one of
                                      the colours (a row of widgets): "FIRST LAST"
  save SCREEN FILE X0 Y0 X1 Y1        keeps the rectangle's pixels (and where it was) in FILE
  differs SCREEN FILE                 the largest difference of a channel (0-255) from FILE's pixels
  count SCREEN RRGGBB X0 Y0 X1 Y1     how many pixels of the rectangle have exactly that colour
  bright SCREEN LEVEL X0 Y0 X1 Y1     how many have every channel at LEVEL (0-255) or above: light
                                      text, whose antialiased glyphs have few pixels of exact white
  like SCREEN RRGGBB X0 Y0 X1 Y1      how many pixels of the rectangle have that colour's hue and
                                      saturation at any brightness: a lit arrow of that colour
"""
import colorsys
import json
import struct
import sys


def read_screen(path):
    data = open(path, "rb").read()
    header_size, row_bytes, colours = (struct.unpack(">I", data[i:i + 4])[0] for i in (0, 48, 76))
    start = header_size + 12 * colours

    def pixel(x, y):  # 4 bytes a pixel, blue first
        at = start + y * row_bytes + 4 * x
        return data[at + 2], data[at + 1], data[at]

    return pixel


def colour(text):
    return tuple(int(text[i:i + 2], 16) for i in (0, 2, 4))


def runs(pixel, along, fixed, first, last):
    run, previous = first, None
    for i in range(first, last + 2):
        now = None if i > last else pixel(fixed, i) if along == "column" else pixel(i, fixed)
        if now != previous and previous is not None:
            print(run, i - 1, "%02x%02x%02x" % previous)
        if now != previous:
            run, previous = i, now


def rows(pixel, x0, y0, x1, y1, colours):
    first = None
    for y in range(y0, y1 + 1):
        has = y < y1 and any(pixel(x, y) in colours for x in range(x0, x1))
        if has and first is None:
            first = y
        if not has and first is not None:
            print(first, y - 1)
            first = None


def rectangle(pixel, x0, y0, x1, y1):
    return [list(pixel(x, y)) for y in range(y0, y1) for x in range(x0, x1)]


def like(pixel, reference, x0, y0, x1, y1):
    hue, saturation, _ = colorsys.rgb_to_hsv(*(c / 255 for c in reference))
    count = 0
    for y in range(y0, y1):
        for x in range(x0, x1):
            h, s, v = colorsys.rgb_to_hsv(*(c / 255 for c in pixel(x, y)))
            turn = min(abs(h - hue), 1 - abs(h - hue))  # hue is a circle
            count += turn < 8 / 360 and abs(s - saturation) < 0.15 and v > 0.15
    return count


def main(command, screen, *args):
    pixel = read_screen(screen)
    if command == "runs":
        runs(pixel, args[0], *map(int, args[1:]))
    elif command == "rows":
        rows(pixel, *map(int, args[:4]), {colour(c) for c in args[4:]})
    elif command == "save":
        x0, y0, x1, y1 = map(int, args[1:])
        json.dump({"at": [x0, y0, x1, y1], "pixels": rectangle(pixel, x0, y0, x1, y1)}, open(args[0], "w"))
    elif command == "differs":
        saved = json.load(open(args[0]))
        now = rectangle(pixel, *saved["at"])
        print(max(abs(a - b) for p, q in zip(saved["pixels"], now) for a, b in zip(p, q)))
    elif command == "count":
        wanted = colour(args[0])
        print(sum(p == wanted for p in map(tuple, rectangle(pixel, *map(int, args[1:])))))
    elif command == "bright":
        level = int(args[0])
        print(sum(min(p) >= level for p in rectangle(pixel, *map(int, args[1:]))))
    elif command == "like":
        print(like(pixel, colour(args[0]), *map(int, args[1:])))
    else:
        sys.exit(f"screen_regions.py: unknown command '{command}'")


if __name__ == "__main__":
    main(*sys.argv[1:])
