# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: the table-shading view rendered remotely by a pvserver.

Renders the scene of view_test.py in the built-in session first, then starts a pvserver on a
free loopback port, connects to it, loads the plugin on both sides, forces remote rendering
and renders the same scene on the server: the images must agree within SPEC's tolerance, also
after switching the specular model on the server. The server is started and stopped here,
with bounded waits; PR_SET_PDEATHSIG kills it should this process die first, and its own
--timeout ends it after a few minutes at most. ClientServerCheck.cmake runs this script in a
private network namespace whose only interface is the loopback one, so nothing but 127.0.0.1
can reach the server."""
import ctypes
import os
import signal
import socket
import subprocess
import time

from paraview.simple import (Connect, CreateView, Disconnect, GetSettingsProxy, LoadPlugin)

import tableshade_paraview as ts

args = ts.arguments("plugin", "tableshade", "bunny", "pvserver", "out")


def out(name):
    return os.path.join(args.out, name)


def render_scene(prefix):
    view = CreateView("RenderViewWithTableShading")
    ts.show_bunny(ts.bunny_pipeline(args.bunny), view)
    ts.show_sphere(ts.sphere_source(), view)
    ts.configure_view(view)
    view.SpecularModel = "Reflection"
    ts.screenshot(view, out(prefix + "_reflection.png"))
    shaded = ts.table_shaded_pixels(view)
    view.SpecularModel = "Halfway"
    ts.screenshot(view, out(prefix + "_halfway.png"))
    return shaded


def free_loopback_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def die_with_parent():
    # Runs in the child before exec: SIGKILL it when this process ends, however it ends.
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def listening(port):
    """Whether a socket of this network namespace listens on the port (/proc/net/tcp: the
    local address in hex, state 0A is LISTEN); looking, unlike connecting, does not take the
    server's one client connection."""
    with open("/proc/net/tcp") as table:
        for line in table.readlines()[1:]:
            fields = line.split()
            if fields[3] == "0A" and int(fields[1].split(":")[1], 16) == port:
                return True
    return False


def start_server(port):
    server = subprocess.Popen(
        [args.pvserver, "--server-port=%d" % port, "--force-offscreen-rendering",
         "--timeout=3"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, preexec_fn=die_with_parent)
    deadline = time.monotonic() + 60.0
    while time.monotonic() < deadline and server.poll() is None:
        if listening(port):
            print("pvserver listens on port %d" % port, flush=True)
            return server
        time.sleep(0.2)
    stop_server(server)
    ts.fail("pvserver did not start listening on port %d" % port)


def stop_server(server):
    if server.poll() is None:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait(timeout=20)
    print("pvserver stopped (exit code %s)" % server.returncode, flush=True)


# 1. The built-in session: the reference images.
LoadPlugin(args.plugin, remote=False)
ts.check(render_scene("builtin") > 10000, "built-in session: the pass shaded the scene")
Disconnect()

# 2. The same scene, rendered by the server.
port = free_loopback_port()
server = start_server(port)
try:
    Connect("localhost", port)
    LoadPlugin(args.plugin, remote=False)
    LoadPlugin(args.plugin, remote=True)
    # Small data is otherwise delivered to the client and rendered there.
    GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0
    # The information property is read on the client, whose copy of the view draws no
    # geometry when the server renders: 0 here proves the image came from the server.
    client_shaded = render_scene("remote")
    Disconnect()
finally:
    stop_server(server)

ts.check(client_shaded == 0, "the client drew no geometry: the server rendered the view")
for model in ("reflection", "halfway"):
    ok, _, _ = ts.diff(args.tableshade, out("remote_%s.png" % model),
                       out("builtin_%s.png" % model))
    ts.check(ok, "client-server = built-in within SPEC tolerance (%s model)" % model)
ok, worst, _ = ts.diff(args.tableshade, out("remote_halfway.png"), out("remote_reflection.png"),
                       limits=False)
ts.check(worst >= 10, "the specular model switched on the server (%d/255)" % worst)
print("client-server test passed", flush=True)
os._exit(0)
