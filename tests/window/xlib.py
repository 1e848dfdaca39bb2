"""The few libX11 calls, events and constants that xdnd_drop.py and read_clipboard.py need, through
ctypes (no python3-xlib needed)."""
import ctypes
import ctypes.util
import select
import time

c_long, c_ulong, c_int = ctypes.c_long, ctypes.c_ulong, ctypes.c_int
ClientMessage, SelectionRequest, SelectionNotify = 33, 30, 31
PropModeReplace, AnyPropertyType = 0, 0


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
x11.XConvertSelection.argtypes = [ctypes.c_void_p, c_ulong, c_ulong, c_ulong, c_ulong, c_ulong]
x11.XGetWindowProperty.argtypes = [ctypes.c_void_p, c_ulong, c_ulong, c_long, c_long, c_int, c_ulong,
                                   ctypes.POINTER(c_ulong), ctypes.POINTER(c_int), ctypes.POINTER(c_ulong),
                                   ctypes.POINTER(c_ulong), ctypes.POINTER(ctypes.c_void_p)]
x11.XFree.argtypes = [ctypes.c_void_p]


def open_display():
    display = x11.XOpenDisplay(None)
    if not display:
        raise SystemExit("cannot open the display")
    return display


def intern(display, *names):
    return {name: x11.XInternAtom(display, name.encode(), 0) for name in names}


def simple_window(display):  # never mapped: it only owns or receives selections and messages
    return x11.XCreateSimpleWindow(display, x11.XDefaultRootWindow(display), 0, 0, 1, 1, 0, 0, 0)



def handle_events(display, handle, seconds):
    """Passes each event to handle until it returns something, which this returns; None after SECONDS."""
    deadline = time.monotonic() + seconds
    event = Event()
    while True:
        while x11.XPending(display):
            x11.XNextEvent(display, ctypes.byref(event))
            result = handle(event)
            if result is not None:
                return result
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        select.select([x11.XConnectionNumber(display)], [], [], left)
