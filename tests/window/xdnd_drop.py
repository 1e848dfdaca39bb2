#!/usr/bin/env python3
"""Drops a file on an X window the way a file manager does, through the XDND protocol (version 5),
with ctypes on libX11 (xdotool cannot drag files):

  xdnd_drop.py WINDOW X Y FILE     WINDOW's id (xdotool search), X Y on the screen

It owns the XdndSelection with a window of its own, sends XdndEnter (one type: text/uri-list) and
XdndPosition, waits for XdndStatus, sends XdndDrop, answers the target's SelectionRequest with
file://FILE, and waits for XdndFinished. Exit status 0 when the drop was accepted and finished, 1
when refused, 2 when the target did not answer within 10 seconds.
"""
import ctypes
import ctypes.util
import os
import select
import sys
import time
import urllib.parse

c_long, c_ulong, c_int = ctypes.c_long, ctypes.c_ulong, ctypes.c_int
ClientMessage, SelectionRequest, SelectionNotify = 33, 30, 31
PropModeReplace, XA_ATOM = 0, 4


class ClientMessageEvent(ctypes.Structure):
    _fields_ = [("type", c_int), ("serial", c_ulong), ("send_event", c_int), ("display", ctypes.c_void_p),
                ("window", c_ulong), ("message_type", c_ulong), ("format", c_int), ("l", c_long * 5)]


class SelectionRequestEvent(ctypes.Structure):
    _fields_ = [("type", c_int), ("serial", c_ulong), ("send_event", c_int), ("display", ctypes.c_void_p),
                ("owner", c_ulong), ("requestor", c_ulong), ("selection", c_ulong), ("target", c_ulong),
                ("property", c_ulong), ("time", c_ulong)]


class SelectionEvent(ctypes.Structure):
    _fields_ = [("type", c_int), ("serial", c_ulong), ("send_event", c_int), ("display", ctypes.c_void_p),
                ("requestor", c_ulong), ("selection", c_ulong), ("target", c_ulong), ("property", c_ulong),
                ("time", c_ulong)]


class Event(ctypes.Union):
    _fields_ = [("type", c_int), ("client", ClientMessageEvent), ("request", SelectionRequestEvent),
                ("selection", SelectionEvent), ("pad", c_long * 24)]


x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XInternAtom.restype = c_ulong
x11.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, c_int]
x11.XDefaultRootWindow.restype = c_ulong
x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
x11.XCreateSimpleWindow.restype = c_ulong
x11.XCreateSimpleWindow.argtypes = [ctypes.c_void_p, c_ulong, c_int, c_int, ctypes.c_uint, ctypes.c_uint,
                                    ctypes.c_uint, c_ulong, c_ulong]
x11.XSetSelectionOwner.argtypes = [ctypes.c_void_p, c_ulong, c_ulong, c_ulong]
x11.XSendEvent.argtypes = [ctypes.c_void_p, c_ulong, c_int, c_long, ctypes.POINTER(Event)]
x11.XChangeProperty.argtypes = [ctypes.c_void_p, c_ulong, c_ulong, c_ulong, c_int, c_int, ctypes.c_char_p, c_int]
x11.XNextEvent.argtypes = [ctypes.c_void_p, ctypes.POINTER(Event)]
x11.XPending.argtypes = [ctypes.c_void_p]
x11.XFlush.argtypes = [ctypes.c_void_p]
x11.XConnectionNumber.argtypes = [ctypes.c_void_p]


def main(target, x, y, path):
    display = x11.XOpenDisplay(None)
    if not display:
        sys.exit("xdnd_drop.py: cannot open the display")
    atom = {name: x11.XInternAtom(display, name.encode(), 0) for name in (
        "XdndSelection", "XdndEnter", "XdndPosition", "XdndStatus", "XdndDrop", "XdndFinished",
        "XdndActionCopy", "text/uri-list")}
    source = x11.XCreateSimpleWindow(display, x11.XDefaultRootWindow(display), 0, 0, 1, 1, 0, 0, 0)
    x11.XSetSelectionOwner(display, atom["XdndSelection"], source, 0)
    uri_list = ("file://" + urllib.parse.quote(os.path.abspath(path)) + "\r\n").encode()

    def send(message, *data):
        event = Event()
        event.client.type, event.client.window, event.client.format = ClientMessage, target, 32
        event.client.message_type = atom[message]
        for i, value in enumerate(data):
            event.client.l[i] = value
        x11.XSendEvent(display, target, 0, 0, ctypes.byref(event))
        x11.XFlush(display)

    def answer(request):  # the file's URI into the requestor's property, then SelectionNotify
        reply = Event()
        reply.selection.type, reply.selection.requestor = SelectionNotify, request.requestor
        reply.selection.selection, reply.selection.target = request.selection, request.target
        reply.selection.time, reply.selection.property = request.time, 0
        if request.target == atom["text/uri-list"]:
            x11.XChangeProperty(display, request.requestor, request.property, request.target, 8, PropModeReplace,
                                uri_list, len(uri_list))
            reply.selection.property = request.property
        x11.XSendEvent(display, request.requestor, 0, 0, ctypes.byref(reply))
        x11.XFlush(display)

    def next_message(wanted):  # the next ClientMessage WANTED to the source, answering requests
        deadline = time.monotonic() + 10
        event = Event()
        while True:
            while x11.XPending(display):
                x11.XNextEvent(display, ctypes.byref(event))
                if event.type == SelectionRequest:
                    answer(event.request)
                elif event.type == ClientMessage and event.client.message_type == atom[wanted]:
                    return event.client
            left = deadline - time.monotonic()
            if left <= 0:
                sys.exit(f"xdnd_drop.py: no {wanted} from window {target:#x} in 10 s")
            select.select([x11.XConnectionNumber(display)], [], [], left)

    send("XdndEnter", source, 5 << 24, atom["text/uri-list"], 0, 0)
    send("XdndPosition", source, 0, (x << 16) | y, 0, atom["XdndActionCopy"])
    if not next_message("XdndStatus").l[1] & 1:
        print("xdnd_drop.py: the window refused the drop", file=sys.stderr)
        return 1
    send("XdndDrop", source, 0, 0)  # time 0 (CurrentTime): the selection is ours whenever it asks
    next_message("XdndFinished")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    try:
        status = main(int(sys.argv[1], 0), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4])
    except SystemExit as stop:
        print(stop, file=sys.stderr)
        status = 2
    sys.exit(status)
