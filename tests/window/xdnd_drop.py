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
import os
import sys
import urllib.parse

sys.dont_write_bytecode = True  # no __pycache__ beside the sources
from xlib import (ClientMessage, Event, PropModeReplace, SelectionNotify, SelectionRequest, handle_events, intern,
                  open_display, simple_window, x11)


def main(target, x, y, path):
    display = open_display()
    atom = intern(display, "XdndSelection", "XdndEnter", "XdndPosition", "XdndStatus", "XdndDrop", "XdndFinished",
                  "XdndActionCopy", "text/uri-list")
    source = simple_window(display)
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
        def handle(event):
            if event.type == SelectionRequest:
                answer(event.request)
            elif event.type == ClientMessage and event.client.message_type == atom[wanted]:
                return event.client
            return None

        message = handle_events(display, handle, 10)
        if message is None:
            sys.exit(f"xdnd_drop.py: no {wanted} from window {target:#x} in 10 s")
        return message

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
