#!/usr/bin/env python3
"""Writes the tiny PNGs that ros_map_test.cpp reads (2x2 pixels each, one per
PNG colour type and bit depth that map_server accepts). Standard library only;
run from this folder to regenerate them."""
import struct
import zlib


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def png(name, width, height, bit_depth, colour_type, rows, palette=None):
    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 on every row
    data = b"\x89PNG\r\n\x1a\n"
    data += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0))
    if palette:
        data += chunk(b"PLTE", b"".join(bytes(c) for c in palette))
    data += chunk(b"IDAT", zlib.compress(raw))
    data += chunk(b"IEND", b"")
    with open(name, "wb") as f:
        f.write(data)


# Top row first. Expected cells are worked out in ros_map_test.cpp.
png("rgb8.png", 2, 2, 8, 2, [bytes([255, 0, 0, 0, 255, 255]), bytes([255, 255, 255, 10, 20, 30])])
png("rgba8.png", 2, 2, 8, 6, [bytes([255, 0, 0, 0, 0, 255, 255, 255]),
                              bytes([255, 255, 255, 7, 10, 20, 30, 128])])
png("gray_alpha8.png", 2, 2, 8, 4, [bytes([0, 255, 255, 0]), bytes([205, 128, 254, 255])])
png("gray16.png", 2, 2, 16, 0, [struct.pack(">HH", 0, 65535), struct.pack(">HH", 205 * 257, 128 * 257)])
png("gray1.png", 2, 2, 1, 0, [bytes([0b10000000]), bytes([0b01000000])])
png("palette8.png", 2, 2, 8, 3, [bytes([0, 1]), bytes([2, 1])],
    palette=[(0, 0, 0), (255, 255, 255), (205, 205, 205)])
