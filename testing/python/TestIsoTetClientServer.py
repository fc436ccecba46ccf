"""Client-server test of the IsoTet plugin: starts pvserver on loopback at a free port,
runs IsoTetClientServerClient.py in pvpython against it, and always kills the server.

usage: python3 TestIsoTetClientServer.py PATH/TO/pvserver PATH/TO/pvpython PATH/TO/IsoTet.so

The client runs in its own process: its exit closes the session cleanly and pvserver then
exits by itself (killing pvserver under a live pvpython session logs a broken pipe). The
server's output is echoed so that the test's error patterns also see the server's errors.
"""
import os
import socket
import subprocess
import sys
import tempfile
import time

SERVER_START_SECONDS = 60
CLIENT_SECONDS = 180  # with the other bounds, under the ctest TIMEOUT of 300 s
SERVER_EXIT_SECONDS = 30


def free_loopback_port():
    # Port 0 lets the kernel choose a free port; closing the socket frees it for pvserver
    # (the short race with another process is acceptable for a test).
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def wait_until_listening(server, log_path, port):
    """Waits for pvserver's "Accepting connection(s)" line; fails if it exits first."""
    deadline = time.monotonic() + SERVER_START_SECONDS
    while time.monotonic() < deadline:
        if server.poll() is not None:
            raise RuntimeError("pvserver exited with %d before listening" % server.returncode)
        with open(log_path) as log:
            if "Accepting connection" in log.read():
                return
        time.sleep(0.2)
    raise RuntimeError("pvserver did not listen on port %d within %d s" % (port, SERVER_START_SECONDS))


pvserver, pvpython, plugin = sys.argv[1:4]
client_script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "IsoTetClientServerClient.py")
port = free_loopback_port()
with tempfile.TemporaryFile("w+") as server_log:
    # No X display in CI; the server never renders here (the client fetches data).
    # PV_PLUGIN_PATH is cleared so that only the client's LoadPlugin brings IsoTet in.
    server = subprocess.Popen(
        [pvserver, "--server-port=%d" % port, "--hostname=127.0.0.1",
         "--disable-xdisplay-test", "--force-offscreen-rendering"],
        stdout=server_log, stderr=subprocess.STDOUT,
        env=dict(os.environ, PV_PLUGIN_PATH=""))
    log_path = "/proc/self/fd/%d" % server_log.fileno()
    try:
        wait_until_listening(server, log_path, port)
        client = subprocess.run([pvpython, client_script, str(port), plugin], timeout=CLIENT_SECONDS)
        if client.returncode != 0:
            raise RuntimeError("the pvpython client failed with %d" % client.returncode)
        server.wait(timeout=SERVER_EXIT_SECONDS)
        if server.returncode != 0:
            raise RuntimeError("pvserver exited with %d" % server.returncode)
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()
        sys.stdout.flush()
        server_log.seek(0)
        print("--- pvserver output ---\n%s--- end of pvserver output ---" % server_log.read())
print("IsoTet client-server test passed")
