// What the window tests need of X that xdotool cannot do:
//   x11_client drop WINDOW X Y URI  drops a file on the window as a file manager does (the XDND
//                                   protocol, version 5: enter, position, drop, then the
//                                   text/uri-list selection); status 0 once the target finished
//   x11_client close WINDOW         asks the window to close as a window manager's close button
//                                   does (WM_DELETE_WINDOW; xdotool's windowclose destroys it)
#include <X11/Xatom.h>
#include <X11/Xlib.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

Display* display = nullptr;

Atom atom(const char* name) {
    return XInternAtom(display, name, False);
}

void send(Window target, Window source, const char* type, long l1, long l2, long l3, long l4) {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.window = target;
    e.xclient.message_type = atom(type);
    e.xclient.format = 32;
    e.xclient.data.l[0] = long(source);
    e.xclient.data.l[1] = l1;
    e.xclient.data.l[2] = l2;
    e.xclient.data.l[3] = l3;
    e.xclient.data.l[4] = l4;
    XSendEvent(display, target, False, NoEventMask, &e);
    XFlush(display);
}

int close_window(Window target) {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.window = target;
    e.xclient.message_type = atom("WM_PROTOCOLS");
    e.xclient.format = 32;
    e.xclient.data.l[0] = long(atom("WM_DELETE_WINDOW"));
    e.xclient.data.l[1] = CurrentTime;
    XSendEvent(display, target, False, NoEventMask, &e);
    XFlush(display);
    XCloseDisplay(display);
    return 0;
}

int drop(Window target, long x, long y, const std::string& uris) {
    const Window source = XCreateSimpleWindow(display, DefaultRootWindow(display), 0, 0, 1, 1, 0, 0, 0);
    const Atom uri_list = atom("text/uri-list");
    XSetSelectionOwner(display, atom("XdndSelection"), source, CurrentTime);
    send(target, source, "XdndEnter", 5L << 24, long(uri_list), 0, 0);
    send(target, source, "XdndPosition", 0, (x << 16) | y, CurrentTime, long(atom("XdndActionCopy")));

    bool dropped = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
        if (!XPending(display)) {
            struct timespec pause {
                0, 5000000
            };
            nanosleep(&pause, nullptr);
            continue;
        }
        XEvent e;
        XNextEvent(display, &e);
        if (e.type == ClientMessage && e.xclient.message_type == atom("XdndStatus") && !dropped) {
            if (!(e.xclient.data.l[1] & 1)) {
                std::fprintf(stderr, "x11_client: the target refused the drop\n");
                return 1;
            }
            send(target, source, "XdndDrop", 0, CurrentTime, 0, 0);
            dropped = true;
        } else if (e.type == SelectionRequest) {
            // The target asks for the dropped data: the URI list on its property.
            const XSelectionRequestEvent& r = e.xselectionrequest;
            XChangeProperty(display, r.requestor, r.property, r.target, 8, PropModeReplace,
                            reinterpret_cast<const unsigned char*>(uris.data()), int(uris.size()));
            XEvent reply{};
            reply.xselection.type = SelectionNotify;
            reply.xselection.requestor = r.requestor;
            reply.xselection.selection = r.selection;
            reply.xselection.target = r.target;
            reply.xselection.property = r.property;
            reply.xselection.time = r.time;
            XSendEvent(display, r.requestor, False, NoEventMask, &reply);
            XFlush(display);
        } else if (e.type == ClientMessage && e.xclient.message_type == atom("XdndFinished")) {
            XCloseDisplay(display);
            return 0;
        }
    }
    std::fprintf(stderr, "x11_client: no answer from the target\n");
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string command = argc > 1 ? argv[1] : "";
    if (!((command == "drop" && argc == 6) || (command == "close" && argc == 3))) {
        std::fprintf(stderr, "usage: x11_client drop WINDOW X Y URI | x11_client close WINDOW\n");
        return 2;
    }
    display = XOpenDisplay(nullptr);
    if (!display) {
        std::fprintf(stderr, "x11_client: cannot open the display\n");
        return 1;
    }
    const Window target = Window(std::strtoul(argv[2], nullptr, 0));
    if (command == "close") return close_window(target);
    return drop(target, std::atol(argv[3]), std::atol(argv[4]), std::string(argv[5]) + "\r\n");
}
