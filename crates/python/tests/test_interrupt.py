"""Ctrl-C ends a long forward simulation within a second with
KeyboardInterrupt, the run holding no GIL meanwhile."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))

SCRIPT_TEMPLATE = textwrap.dedent("""
    import sys, threading, time
    sys.path.insert(0, %r)
    import mechanisms as m
    import ranotor as rt
    ticks = []
    # A Python thread that runs while the simulation does: the GIL is released.
    threading.Thread(target=lambda: [ticks.append(time.sleep(0.01)) for _ in range(10**6)], daemon=True).start()
    print("started", flush=True)
    try:
        # About 10^7 fixed steps: minutes of work; output rows: ROWS.
        m.pendulum().forward_dynamics(1000.0, ROWS, integrator=rt.rk4(1e-4), max_steps=10**8, progress=False)
    except KeyboardInterrupt:
        print("interrupted", len(ticks), flush=True)
        sys.exit(3)
    print("finished", flush=True)
""")


def script(rows):
    return SCRIPT_TEMPLATE.replace("ROWS", str(rows)) % HERE


# 100000 rows: one every 0.01 s of simulated time (100 steps); 1 row: the
# only output at the end, so Ctrl-C is seen within the steps.
@pytest.mark.parametrize("rows", [100000, 1])
def test_ctrl_c_stops_a_long_simulation_within_a_second(rows):
    p = subprocess.Popen([sys.executable, "-c", script(rows)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "started"
        time.sleep(2.0)
        assert p.poll() is None, "the simulation ended before the signal"
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=10)
        took = time.monotonic() - sent
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 3, (out, err)
    assert took < 1.0, took
    words = out.split()
    assert words[0] == "interrupted"
    # The other thread ran during the two seconds (about 200 ticks with the GIL free).
    assert int(words[1]) > 50, out
