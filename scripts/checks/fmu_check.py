"""The expander's FMU in FMPy: validation, agreement with `expander free
--inputs`, independence of the communication step, refusal of bad values.

Usage: python fmu_check.py EXPANDER_BINARY WORK_DIR

The FMU and `expander free --inputs` are one computation (the same machine
stepped to the same times from the same inputs), so at the 1 ms points
their speeds agree to the last bit; the bound is 1e-9 of the speed. The
inputs must be the same bits: between two rows of its input table FMPy
sets w0 v0 + (1 - w0) v1, which for two equal rows is not always v0 (a
last-bit change), and at this tolerance a last-bit change of the load
alone moves the speed by 1e-9 to 3e-9 (the adaptive steps and the
projection's iterations then differ). FMPy's table therefore has a row at
every communication point, where its interpolation returns the row's
value exactly.

Both runs integrate with free_running.rtol = 1e-11. The integrator's
global error over this 0.3 s run is far above rtol: the speeds at rtol
1e-11 and 1e-13 differ by 1e-7 of the speed at 0.3 s. Runs whose step
boundaries differ (1 ms against 50 ms communication steps: the unit
restarts its integration at every communication point) differ by up to
about that much: the bound is 5e-7 (measured 1.6e-7).
"""

import contextlib
import csv
import io
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.model_description import read_model_description
from fmpy import extract

EXPANDER, WORK = sys.argv[1], Path(sys.argv[2])
RTOL = 1e-11
STOP = 0.3
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    subprocess.run([EXPANDER, *args], check=True, stdout=subprocess.DEVNULL)


params = WORK / "tight.toml"
params.write_text(f"[free_running]\nrtol = {RTOL}\n\n[operation]\nfilling_deg = 15.0\n")
fmu = WORK / "expander.fmu"
run("fmu", "--params", str(params), "--out", str(fmu))

# 1. fmpy validate finds no problems.
v = subprocess.run([sys.executable, "-m", "fmpy.cli", "validate", str(fmu)],
                   capture_output=True, text=True)
if v.returncode != 0:
    v = subprocess.run(["fmpy", "validate", str(fmu)], capture_output=True, text=True)
check(v.returncode == 0 and "problem" not in v.stdout.lower().replace("no problems", ""),
      f"fmpy validate: {v.stdout.strip()} {v.stderr.strip()}")

md = read_model_description(str(fmu))
start = {var.name: float(var.start) for var in md.modelVariables if var.start is not None}
load0 = start["load_torque_nm"]
p_adm0 = start["admission_pressure_pa"]

# 2. A step in the load torque at 0.1 s and in the admission pressure at 0.2 s,
# at communication points (k * 1 ms, as FMPy computes them).
T_LOAD, T_PRESSURE = 100 * 1e-3, 200 * 1e-3


def inputs_at(t, after):
    """The table's inputs at t (after a step at t when `after`)."""
    def past(t_step):
        return t > t_step + 1e-12 or (after and abs(t - t_step) <= 1e-12)

    load = load0 + 10.0 if past(T_LOAD) else load0
    p = 1.1 * p_adm0 if past(T_PRESSURE) else p_adm0
    return p, load


rows = [(0.0, *inputs_at(0.0, True)), (T_LOAD, *inputs_at(T_LOAD, True)),
        (T_PRESSURE, *inputs_at(T_PRESSURE, True))]
table = WORK / "inputs.csv"
with open(table, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["time_s", "admission_pressure_pa", "load_torque_nm"])
    for r in rows:
        w.writerow([repr(x) for x in r])
run("free", "--params", str(params), "--inputs", str(table), "--until", str(STOP),
    "--every", "0.001", "--out", str(WORK / "free"))
with open(WORK / "free" / "free_inputs.csv") as f:
    free_rows = list(csv.DictReader(f))
free_t = np.array([float(r["time_s"]) for r in free_rows])
free_w = np.array([float(r["shaft_speed_rad_s"]) for r in free_rows])


def signals(interval):
    """FMPy's input table for communication steps of `interval`: a row at
    every communication point (where FMPy sets the row's value exactly),
    and a step as two rows at one time (left, right value)."""
    n = int(round(STOP / interval))
    out = []
    for k in range(n + 1):
        t = k * interval
        if min(abs(t - T_LOAD), abs(t - T_PRESSURE)) <= 1e-12:
            out.append((t, *inputs_at(t, False)))
        out.append((t, *inputs_at(t, True)))
    return np.array(out, dtype=[("time", float), ("admission_pressure_pa", float),
                                ("load_torque_nm", float)])


def simulate(interval, unit=fmu):
    return simulate_fmu(str(unit), stop_time=STOP, output_interval=interval, input=signals(interval),
                        output=["shaft_speed_rad_s", "shaft_angle_rad"])


fine = simulate(1e-3)
check(len(fine) == len(free_t) and np.allclose(fine["time"], free_t, rtol=0, atol=1e-12),
      f"the FMU's 1 ms points are the command's samples ({len(fine)} and {len(free_t)})")
worst = np.max(np.abs(fine["shaft_speed_rad_s"] - free_w) / np.abs(free_w))
check(worst <= 1e-9, f"shaft speed, FMU against expander free: {worst:.2e} of the speed (at most 1e-9)")
# At a step's own time the command writes the outputs under the new inputs,
# FMPy those before them (it samples after doStep, then sets the inputs): the
# state re-solved under the new inputs may differ there in its last bit.
steps_k = [int(round(T_LOAD / 1e-3)), int(round(T_PRESSURE / 1e-3))]
differ = [k for k in np.flatnonzero(fine["shaft_speed_rad_s"] != free_w) if k not in steps_k]
check(not differ, f"the speeds are equal to the last bit but at the steps' instants (differ at {differ[:5]})")
check(free_w[-1] != free_w[100], "the speed moves after the steps")

coarse = simulate(0.05)
idx = [int(round(t / 1e-3)) for t in coarse["time"]]
diff = np.max(np.abs(coarse["shaft_speed_rad_s"] - fine["shaft_speed_rad_s"][idx])
              / np.abs(fine["shaft_speed_rad_s"][idx]))
check(diff <= 5e-7, f"communication steps 50 ms against 1 ms: {diff:.2e} of the speed (at most 5e-7)")

# FMI 2.0: the same library behind the 2.0 functions and description.
fmu2 = WORK / "expander2.fmu"
run("fmu", "--fmi-version", "2", "--params", str(params), "--out", str(fmu2))
v2 = subprocess.run(["fmpy", "validate", str(fmu2)], capture_output=True, text=True)
check(v2.returncode == 0 and "problem" not in v2.stdout.lower().replace("no problems", ""),
      f"fmpy validate, FMI 2.0: {v2.stdout.strip()} {v2.stderr.strip()}")
md2 = read_model_description(str(fmu2))
check(md2.fmiVersion == "2.0" and md2.coSimulation is not None, "the 2.0 description is co-simulation")
fine2 = simulate(1e-3, fmu2)
worst2 = np.max(np.abs(fine2["shaft_speed_rad_s"] - free_w) / np.abs(free_w))
check(worst2 <= 1e-9,
      f"shaft speed, FMI 2.0 FMU against expander free: {worst2:.2e} of the speed (at most 1e-9)")
f2 = FMU2Slave(guid=md2.guid, unzipDirectory=extract(str(fmu2)),
               modelIdentifier=md2.coSimulation.modelIdentifier, instanceName="bad2")
f2.instantiate(callbacks=None, loggingOn=False)
f2.setupExperiment(startTime=0.0)
f2.enterInitializationMode()
f2.exitInitializationMode()
printed = io.StringIO()
with contextlib.redirect_stdout(printed):  # FMPy's default logger prints
    try:
        f2.setReal([md2.modelVariables[3].valueReference], [math.nan])
        status2 = None
    except Exception as e:
        status2 = getattr(e, "status", str(e))
f2.terminate()
f2.freeInstance()
check(status2 is not None and "load_torque_nm" in printed.getvalue(),
      f"FMI 2.0, NaN input: status {status2}, logged: {printed.getvalue().strip()[:120]}")

# 3. Bad values: an error status and a logged message, never a crash.
unzip = extract(str(fmu))
vr = {var.name: var.valueReference for var in md.modelVariables}


def instance(log):
    f = FMU3Slave(guid=md.guid, unzipDirectory=unzip,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")

    def logger(env, status, category, message):
        log.append((status, message.decode() if isinstance(message, bytes) else message))

    f.instantiate(logMessage=logger)
    return f


def refused(what, action, needle):
    log = []
    f = instance(log)
    try:
        action(f)
        status = None
    except Exception as e:  # fmpy raises on an error status
        status = getattr(e, "status", str(e))
    messages = " | ".join(m for _, m in log)
    check(status is not None and needle in messages,
          f"{what}: status {status}, logged: {messages[:160]}")
    f.freeInstance()


def started(f):
    f.enterInitializationMode(startTime=0.0)
    f.exitInitializationMode()


def nan_input(f):
    started(f)
    f.setFloat64([vr["load_torque_nm"]], [math.nan])


def negative_pressure(f):
    started(f)
    f.setFloat64([vr["admission_pressure_pa"]], [-1e5])
    f.doStep(0.0, 1e-3)


def parameter_out_of_limits(f):
    f.setFloat64([vr["free_running.flywheel_inertia_kgm2"]], [-1.0])
    started(f)


def negative_step(f):
    started(f)
    f.doStep(0.0, -1e-3)


refused("NaN input", nan_input, "load_torque_nm")
refused("negative admission pressure", negative_pressure, "steam.admission_pressure_pa")
refused("parameter outside its limits", parameter_out_of_limits, "free_running.flywheel_inertia_kgm2")
refused("doStep with a negative step", negative_step, "communicationStepSize")

n = 12 + 4
print(f"{n - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
