"""The expander's imposed-speed FMU (`expander fmu --imposed-speed`) in
FMPy: validation, the shaft torque at a constant imposed speed against the
revolution of `expander run` at that speed, a speed change, refusal of a
negative speed.

Usage: python fmu_imposed_check.py EXPANDER_BINARY WORK_DIR

At a constant speed the unit solves the constant-speed model of `expander
run` at the angle the shaft has turned to: with communication points one
step of the revolution apart, the torque it delivers is the revolution's
-brake_torque_nm at the same angles. Both assemble the same configurations
to the assembly's tolerance (1e-10 of the size) from different predictions
(the unit solves every half degree, the run every degree), so the bound is
1e-8 of the largest torque (measured 1e-11).
"""

import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.model_description import read_model_description
from fmpy import extract

EXPANDER, WORK = sys.argv[1], Path(sys.argv[2])
RPM, STEPS = 3000.0, 360
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    subprocess.run([EXPANDER, *args], check=True, stdout=subprocess.DEVNULL)


params = WORK / "imposed.toml"
params.write_text(f"[operation]\nfilling_deg = 15.0\nspeed_rpm = {RPM}\nsteps_per_revolution = {STEPS}\n")
fmu = WORK / "imposed.fmu"
run("fmu", "--imposed-speed", "--params", str(params), "--out", str(fmu))

# 1. fmpy validate finds no problems.
v = subprocess.run(["fmpy", "validate", str(fmu)], capture_output=True, text=True)
check(v.returncode == 0 and "problem" not in v.stdout.lower().replace("no problems", ""),
      f"fmpy validate: {v.stdout.strip()} {v.stderr.strip()}")

fmu2 = WORK / "imposed2.fmu"
run("fmu", "--imposed-speed", "--fmi-version", "2", "--params", str(params), "--out", str(fmu2))
v2 = subprocess.run(["fmpy", "validate", str(fmu2)], capture_output=True, text=True)
check(v2.returncode == 0 and "problem" not in v2.stdout.lower().replace("no problems", ""),
      f"fmpy validate, FMI 2.0: {v2.stdout.strip()} {v2.stderr.strip()}")

md = read_model_description(str(fmu))
names = {var.name: var for var in md.modelVariables}
omega = RPM * math.pi / 30.0
check(names["imposed_speed_rad_s"].causality == "input"
      and math.isclose(float(names["imposed_speed_rad_s"].start), omega, rel_tol=1e-15),
      "the imposed speed is an input starting at operation.speed_rpm")
check("free_running.flywheel_inertia_kgm2" not in names and "load_torque_nm" not in names,
      "no load torque input and no free-running parameters")

# 2. A constant speed against the revolution of `expander run`.
run("run", "--rpm", str(RPM), "--params", str(params), "--out", str(WORK / "run"))
with open(WORK / "run" / "n3000_fill15.csv") as f:
    rows = list(csv.DictReader(f))
torque = np.array([-float(r["brake_torque_nm"]) for r in rows])
lateral = np.array([float(r["piston1.lateral_force_cylinder_tangential_n"]) for r in rows])
dt = (2.0 * math.pi / STEPS) / omega
res = simulate_fmu(str(fmu), stop_time=(STEPS - 1) * dt, output_interval=dt,
                   output=["shaft_torque_nm", "shaft_angle_rad", "shaft_speed_rad_s",
                           "piston1_lateral_force_tangential_n"])
check(len(res) == len(torque), f"one communication point per step of the revolution ({len(res)})")
scale = np.abs(torque).max()
worst = np.abs(res["shaft_torque_nm"] - torque).max() / scale
check(worst <= 1e-8, f"shaft torque against expander run: {worst:.2e} of the largest (at most 1e-8)")
worst_l = np.abs(res["piston1_lateral_force_tangential_n"] - lateral).max() / np.abs(lateral).max()
check(worst_l <= 1e-8, f"piston 1's lateral force against expander run: {worst_l:.2e} (at most 1e-8)")
angles = 2.0 * math.pi * np.arange(STEPS) / STEPS
angle_err = np.abs(res["shaft_angle_rad"] - angles).max()
speed_err = np.abs(res["shaft_speed_rad_s"] / omega - 1.0).max()
check(angle_err <= 1e-9 and speed_err <= 1e-12,
      f"the shaft angle and speed are the imposed ones ({angle_err:.1e} rad, {speed_err:.1e})")

# 3. A speed change at 10 ms: the angle goes on from where it was at the new speed.
t1, stop = 0.01, 0.02
signals = np.array([(0.0, omega), (t1, omega), (t1, 0.5 * omega), (stop, 0.5 * omega)],
                   dtype=[("time", float), ("imposed_speed_rad_s", float)])
res = simulate_fmu(str(fmu), stop_time=stop, output_interval=1e-3, input=signals,
                   output=["shaft_angle_rad", "shaft_speed_rad_s"])
expected = np.where(res["time"] <= t1 + 1e-12, omega * res["time"],
                    omega * t1 + 0.5 * omega * (res["time"] - t1))
check(np.abs(res["shaft_angle_rad"] - expected).max() <= 1e-9,
      f"after a speed change the angle goes on at the new speed "
      f"({np.abs(res['shaft_angle_rad'] - expected).max():.1e} rad)")

# 4. A negative speed: an error status and a logged message, never a crash.
unzip = extract(str(fmu))
log = []
f = FMU3Slave(guid=md.guid, unzipDirectory=unzip,
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
f.instantiate(logMessage=lambda env, status, cat, msg: log.append(
    msg.decode() if isinstance(msg, bytes) else msg))
f.enterInitializationMode(startTime=0.0)
f.exitInitializationMode()
try:
    f.setFloat64([names["imposed_speed_rad_s"].valueReference], [-1.0])
    status = None
except Exception as e:
    status = getattr(e, "status", str(e))
f.freeInstance()
messages = " | ".join(log)
check(status is not None and "imposed_speed_rad_s" in messages,
      f"negative imposed speed: status {status}, logged: {messages[:160]}")

n = 10
print(f"{n - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
