#!/usr/bin/env python3
"""Prints the X clipboard's text (the CLIPBOARD selection as UTF8_STRING), as `xclip -o -selection
clipboard` would, with ctypes on libX11 (no xclip or xsel here). Exit status 1 when no program owns
the clipboard or its owner does not answer within 10 seconds.

  read_clipboard.py
"""
import ctypes
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the sources
from xlib import AnyPropertyType, SelectionNotify, c_int, c_ulong, handle_events, intern, open_display, simple_window, x11


def main():
    display = open_display()
    atom = intern(display, "CLIPBOARD", "UTF8_STRING", "SHADELAB_CLIPBOARD")
    window = simple_window(display)
    x11.XConvertSelection(display, atom["CLIPBOARD"], atom["UTF8_STRING"], atom["SHADELAB_CLIPBOARD"], window, 0)
    x11.XFlush(display)
    notify = handle_events(display, lambda e: e.selection if e.type == SelectionNotify else None, 10)
    if notify is None or notify.property == 0:
        sys.exit("read_clipboard.py: " + ("no answer in 10 s" if notify is None else "nothing on the clipboard"))
    kind, size, count, left, data = c_ulong(), c_int(), c_ulong(), c_ulong(), ctypes.c_void_p()
    x11.XGetWindowProperty(display, window, notify.property, 0, 1 << 24, 1, AnyPropertyType, ctypes.byref(kind),
                           ctypes.byref(size), ctypes.byref(count), ctypes.byref(left), ctypes.byref(data))
    sys.stdout.buffer.write(ctypes.string_at(data, count.value) if data else b"")
    if data:
        x11.XFree(data)


if __name__ == "__main__":
    main()
