"""A model file's FMU in FMPy: validation, agreement with `mbs run` of the
same file, refusal of bad values.

Usage: python fmu_model.py MBS_BINARY MODEL_FILE WORK_DIR

The file integrates with Dormand-Prince at rtol 1e-10. A run of the unit
to the end in one communication step takes the integrator's steps of
`mbs run` and must end on its last row bit for bit (the CSV's numbers read
back to the same doubles). At 1 ms communication steps the unit restarts
the integrator at every point while `mbs run` steps across them: the
outputs then agree to the integrator's accuracy, within 1e-7 of each
output's range over the run (measured 7e-9 at the file's torque, 1.7e-8
at 0.5 N m).
"""

import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
from fmpy import extract, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.model_description import read_model_description

MBS, MODEL, WORK = sys.argv[1], sys.argv[2], Path(sys.argv[3])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def mbs(*args):
    subprocess.run([MBS, *args], check=True, stdout=subprocess.DEVNULL)


def table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


fmu = WORK / "model.fmu"
mbs("fmu", MODEL, "--out", str(fmu))

# 1. fmpy validate finds no problems.
v = subprocess.run([sys.executable, "-m", "fmpy.cli", "validate", str(fmu)],
                   capture_output=True, text=True)
if v.returncode != 0:
    v = subprocess.run(["fmpy", "validate", str(fmu)], capture_output=True, text=True)
check(v.returncode == 0 and "problem" not in v.stdout.lower().replace("no problems", ""),
      f"fmpy validate: {v.stdout.strip()} {v.stderr.strip()}")

md = read_model_description(str(fmu))
outputs = [var.name for var in md.modelVariables if var.causality == "output"]
units = {var.name: var.declaredType.unit if var.declaredType else var.unit
         for var in md.modelVariables}
check(units.get("drive_torque_nm") == "N.m" and units.get("crank_in_plane.rotation_rad") == "rad",
      f"SI units in the description ({units.get('drive_torque_nm')}, "
      f"{units.get('crank_in_plane.rotation_rad')})")


def compare(result, run, what, bound):
    """The largest difference of an output from the run's, relative to the
    output's range over the run. The energy balance is left out: constant
    for an exact solution, its range is its drift (1e-10 J), which the
    restarts change; its own check is below."""
    worst, where = 0.0, ""
    for name in outputs:
        if name == "energy_balance_j":
            continue
        ref = run[name]
        d = float(np.max(np.abs(result[name] - ref)) / max(np.ptp(ref), 1e-300))
        if d > worst:
            worst, where = d, name
    check(worst <= bound, f"{what}: {worst:.2e} of the outputs' ranges, at most 1e-7 ({where})")


# 2. The file's torque (the input's start value): mbs run against the unit.
mbs("run", MODEL, "--out", str(WORK / "run"))
run = table(WORK / "run" / "run.csv")
fine = simulate_fmu(str(fmu), stop_time=0.5, output_interval=1e-3, output=outputs)
check(len(fine) == len(run["time_s"]) and np.allclose(fine["time"], run["time_s"], rtol=0, atol=1e-12),
      f"the unit's 1 ms points are the run's rows ({len(fine)} and {len(run['time_s'])})")
compare(fine, run, "1 ms communication steps against mbs run", 1e-7)
whole = simulate_fmu(str(fmu), stop_time=0.5, output_interval=0.5, output=outputs)
same = all(whole[name][-1] == run[name][-1] for name in outputs)
check(same, "one communication step to 0.5 s ends on mbs run's last row, bit for bit")

# 3. Another constant torque as an input table, against mbs run of the file
# with that torque.
torque = 0.5
signals = np.array([(0.0, torque), (0.5, torque)],
                   dtype=[("time", float), ("drive_torque_nm", float)])
driven = simulate_fmu(str(fmu), stop_time=0.5, output_interval=1e-3, input=signals, output=outputs)
mbs("run", MODEL, "--set", f"forces[0].torque=[0.0, 0.0, {torque}]", "--out", str(WORK / "run5"))
compare(driven, table(WORK / "run5" / "run.csv"), f"input {torque} N m against mbs run with it", 1e-7)

# 4. A step in the torque: 1 ms and 10 ms communication steps agree, and
# the energy balance (kinetic + potential - works) stays constant.
step = np.array([(0.0, 0.2), (0.25, 0.2), (0.25, 1.5), (0.5, 1.5)],
                dtype=[("time", float), ("drive_torque_nm", float)])
a = simulate_fmu(str(fmu), stop_time=0.5, output_interval=1e-3, input=step, output=outputs)
b = simulate_fmu(str(fmu), stop_time=0.5, output_interval=1e-2, input=step, output=outputs)
speed = "crank.angular_velocity_world_z_rad_s"
diff = float(np.max(np.abs(b[speed] - a[speed][::10])) / np.ptp(a[speed]))
check(diff <= 1e-7, f"a torque step: 10 ms against 1 ms steps, {diff:.2e} of the speed's range")
drift = float(np.max(np.abs(a["energy_balance_j"] - a["energy_balance_j"][0])))
angle = "crank_in_plane.rotation_rad"
k = int(round(0.25 / 1e-3))
work = 0.2 * (a[angle][k] - a[angle][0]) + 1.5 * (a[angle][-1] - a[angle][k])
check(drift <= 1e-8 * work,
      f"energy balance across the step drifts {drift:.2e} J, at most 1e-8 of the torque's work {work:.3g} J")
check(a[speed][-1] > run[speed][-1], "the larger torque speeds the crank up more")

# 5. Bad values: an error status and a logged message, never a crash.
unzip = extract(str(fmu))
vr = {var.name: var.valueReference for var in md.modelVariables}


def refused(what, action, needle):
    log = []

    def logger(env, status, category, message):
        log.append(message.decode() if isinstance(message, bytes) else message)

    f = FMU3Slave(guid=md.guid, unzipDirectory=unzip,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
    f.instantiate(logMessage=logger)
    try:
        action(f)
        status = None
    except Exception as e:  # fmpy raises on an error status
        status = getattr(e, "status", str(e))
    messages = " | ".join(log)
    check(status is not None and needle in messages,
          f"{what}: status {status}, logged: {messages[:160]}")
    f.freeInstance()


def started(f):
    f.enterInitializationMode(startTime=0.0)
    f.exitInitializationMode()


def nan_input(f):
    started(f)
    f.setFloat64([vr["drive_torque_nm"]], [math.nan])


def negative_step(f):
    started(f)
    f.doStep(0.0, -1e-3)


def bad_parameter(f):
    f.setFloat64([vr["parameters.slider_mass"]], [-1.0])
    started(f)


refused("NaN input", nan_input, "drive_torque_nm")
refused("doStep with a negative step", negative_step, "communicationStepSize")
refused("a parameter making a negative mass", bad_parameter, "bodies[2].mass")

total = 12
print(f"{total - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
