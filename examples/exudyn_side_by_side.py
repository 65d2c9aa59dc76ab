"""The expander's 12 bodies in Exudyn beside ours: one constant-speed
revolution without steam, timed in both codes, with a check that both solve
the same problem (the joint reactions agree to a stated tolerance).

    python examples/exudyn_side_by_side.py [--rpm 2000] [--steps 360] [--repeats 20] [--rounds 3]

`examples/exudyn_side_by_side.sh` makes the virtual environment (Exudyn
1.13.6 from the package index), builds what it needs and runs this. It
needs `target/release/expander` (the model file, `expander export`) and
`target/release/examples/side_by_side` (our revolution: its time, the
assembled poses and velocities at phi = 0, our reactions). Without Exudyn
the comparison is skipped with a message (exit 0); a disagreement beyond
the tolerance exits 1.

Exudyn's set-up: the shaft's rotation driven at the velocity level (a
coordinate constraint on the z angle of an Rxyz node, rate omega),
Euler-parameter nodes for the other bodies, the EigenSparse linear solver
(EigenDense, `--solver`, took 1.3-1.5x as long when this was written), its
generalized-alpha at 360 steps a revolution. The cylinders are generic
joints free along z (its prismatic joint took as long). Both times include
each code's set-up of the revolution (ours: model build, pattern, order,
symbolic analysis, assembly; Exudyn's: Assemble) and record reactions every
step (ours every joint's, Exudyn's the four compared). The times are the
thread's processor time, which the machine's other load changes least.

The gear. Our gear is the no-slip condition at the pitch point C (its
multiplier the tooth force at C); here the plate's spin is held by the
equivalent condition that the plate's Euler parameter e3 stays 0 (the plate
turns about horizontal axes only: Rz(phi) Rx(alpha) Rz(-phi)). The motion is
the same, but the reaction is a couple instead of a force at C, so the
plate and shaft bearings' forces differ by the tooth force between the two
models. The rods' and cylinders' reactions do not depend on how the plate is
held (the plate's motion is the same), so those are compared: the rod 1 and
rod 3 plate balls, the rod 1 piston ball and the piston 1 cylinder.
Without steam the brake torque is 0 to round-off (the five pistons' energy
sums to a constant), so it is not compared.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
import tomllib

try:
    import numpy as np
    import exudyn as exu
except ImportError as missing:
    np = exu = None
    MISSING = missing.name

# Largest difference of a compared reaction, relative to that joint's peak
# force over the revolution, from Exudyn's step STARTUP on. Exudyn integrates
# the motion (generalized-alpha, second order, one step per degree, spectral
# radius 0.5 to damp its index-3 multipliers' oscillation); ours is the
# exact inverse dynamics of the prescribed motion. Its multipliers start from
# its computed initial accelerations and settle within a few steps (1.6e-2
# of the piston's peak at step 4 when this was written, printed apart);
# from then on the integrated accelerations differ by O((omega h)^2), about
# 3e-4 of their size, and the reactions with them (1e-4 to 2e-4 of the
# balls' peaks measured, 9e-4 of the cylinder's, whose lateral force is a
# small difference of the rod's).
TOLERANCE = 2e-3
STARTUP = 10

# The joints compared (the same names in the model file and in Exudyn's
# system here).
COMPARED = ("rod1_plate_ball", "rod3_plate_ball", "rod1_piston_ball", "piston1_cylinder")


def fail(message):
    print(f"error: {message}", file=sys.stderr)
    sys.exit(1)


def run(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as e:
        fail(f"cannot run {cmd[0]}: {e} (build it: cargo build --release -p expander "
             "&& cargo build --release --example side_by_side)")
    if r.returncode != 0:
        fail(f"{' '.join(cmd)} failed: {r.stderr.strip()}")
    return r.stdout


def quat_matrix(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


class Machine:
    """The model file's bodies and joints at the assembled poses of ours."""

    def __init__(self, model, ours):
        self.model = model
        self.state = {b["name"]: b for b in ours["bodies"]}
        self.bodies = {b["name"]: b for b in model["bodies"]}
        self.markers = {m["name"]: m for m in model["markers"]}
        self.joints = {j["name"]: j for j in model["joints"]}

    def pose(self, body):
        if body == "ground":
            return np.zeros(3), np.eye(3)
        s = self.state[body]
        return np.array(s["position_m"]), quat_matrix(s["quaternion_wxyz"])

    def point(self, marker):
        """A marker's origin in the world [m]."""
        m = self.markers[marker]
        x, r = self.pose(m["body"])
        return x + r @ np.array(m["position"], dtype=float)

    def axis(self, marker):
        """A marker's z axis in the world."""
        m = self.markers[marker]
        _, r = self.pose(m["body"])
        q = m.get("orientation", {}).get("quaternion", [1.0, 0.0, 0.0, 0.0])
        return r @ quat_matrix(q) @ np.array([0.0, 0.0, 1.0])


def build(exu, machine, omega, steps):
    """The Exudyn system of one revolution; returns (mbs, sensors by joint)."""
    from exudyn.utilities import RigidBodyInertia

    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    ground = mbs.CreateGround(referencePosition=[0, 0, 0])
    g = machine.model["gravity"]
    body = {"ground": ground}
    for name, b in machine.bodies.items():
        s = machine.state[name]
        inertia = RigidBodyInertia(mass=b["mass"], inertiaTensor=np.diag(b["inertia"]))
        node_type = exu.NodeType.RotationRxyz if name == "shaft" else exu.NodeType.RotationEulerParameters
        body[name] = mbs.CreateRigidBody(
            inertia=inertia,
            referencePosition=s["position_m"],
            referenceRotationMatrix=quat_matrix(s["quaternion_wxyz"]),
            initialVelocity=s["velocity_mps"],
            initialAngularVelocity=s["angular_velocity_rad_s"],
            gravity=g,
            nodeType=node_type,
        )
    node = {n: mbs.GetObject(b)["nodeNumber"] for n, b in body.items() if n != "ground"}
    joint = {}
    for name, j in machine.joints.items():
        kind = j["type"]
        if kind == "gear":
            continue
        mi, mj = j["marker_i"], j["marker_j"]
        bodies = [body[machine.markers[mi]["body"]], body[machine.markers[mj]["body"]]]
        at = machine.point(mi).tolist()
        if kind == "ball":
            joint[name] = mbs.CreateSphericalJoint(itemNumbers=bodies, position=at)
        elif kind == "revolute":
            joint[name] = mbs.CreateRevoluteJoint(itemNumbers=bodies, position=at, axis=machine.axis(mj).tolist())
        elif kind == "prismatic":
            # Free along z of the joint frame, whose axes are the second
            # marker's (the cylinder's, fixed to the ground).
            _, r = machine.pose(machine.markers[mj]["body"])
            q = machine.markers[mj].get("orientation", {}).get("quaternion", [1.0, 0.0, 0.0, 0.0])
            joint[name] = mbs.CreateGenericJoint(itemNumbers=bodies, position=at,
                                                 rotationMatrixAxes=r @ quat_matrix(q),
                                                 constrainedAxes=[1, 1, 0, 1, 1, 1])
        else:
            fail(f"joint `{name}`: kind `{kind}` has no translation here")
    fixed = mbs.AddNode(exu.itemInterface.NodePointGround(referenceCoordinates=[0, 0, 0]))
    m_fixed = mbs.AddMarker(exu.itemInterface.MarkerNodeCoordinate(nodeNumber=fixed, coordinate=0))
    # The brake: the shaft's z angle at the rate omega (velocity level).
    m_phi = mbs.AddMarker(exu.itemInterface.MarkerNodeCoordinate(nodeNumber=node["shaft"], coordinate=5))
    mbs.AddObject(exu.itemInterface.CoordinateConstraint(
        markerNumbers=[m_fixed, m_phi], offset=omega, velocityLevel=True))
    # The gear: the plate's Euler parameter e3 stays at its reference, 0.
    m_e3 = mbs.AddMarker(exu.itemInterface.MarkerNodeCoordinate(nodeNumber=node["plate"], coordinate=6))
    mbs.AddObject(exu.itemInterface.CoordinateConstraint(markerNumbers=[m_fixed, m_e3]))
    sensors = {}
    for name in COMPARED:
        kind = machine.joints[name]["type"]
        # A prismatic joint gives its force in its own frame only: marker
        # 0's joint frame on body i, which the joint keeps from turning
        # (a piston's frame stays as assembled).
        local = kind == "prismatic"
        to_world = np.eye(3)
        if local:
            mi = machine.joints[name]["marker_i"]
            _, r = machine.pose(machine.markers[mi]["body"])
            to_world = r @ np.array(mbs.GetObject(joint[name])["rotationMarker0"])
        output = exu.OutputVariableType.ForceLocal if local else exu.OutputVariableType.Force
        sensor = mbs.AddSensor(exu.itemInterface.SensorObject(
            objectNumber=joint[name], storeInternal=True, outputVariableType=output))
        sensors[name] = (sensor, to_world)
    return mbs, sensors


def settings(exu, period, steps, solver):
    s = exu.SimulationSettings()
    s.timeIntegration.endTime = period
    s.timeIntegration.numberOfSteps = steps
    s.timeIntegration.verboseMode = 0
    s.timeIntegration.generalizedAlpha.spectralRadius = 0.5
    s.linearSolver.solverType = getattr(exu.LinearSolverType, solver)
    s.solution.file.write = False
    s.solution.sensors.writePeriod = period / steps
    s.show.computationTime = False
    s.show.statistics = False
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rpm", type=float, default=2000.0, help="shaft speed [rpm]")
    ap.add_argument("--steps", type=int, default=360, help="steps per revolution")
    ap.add_argument("--repeats", type=int, default=20, help="timed revolutions in each code, per round")
    ap.add_argument("--rounds", type=int, default=3, help="rounds of timing, ours then Exudyn's")
    ap.add_argument("--target", default="target/release", help="where the release build is")
    ap.add_argument("--solver", default="EigenSparse", choices=["EigenSparse", "EigenDense"],
                    help="Exudyn's linear solver")
    a = ap.parse_args()
    if a.rpm <= 0 or a.steps < 2 * STARTUP or a.repeats < 1 or a.rounds < 1:
        fail(f"--rpm must be positive, --steps at least {2 * STARTUP}, --repeats and --rounds at least 1")
    if exu is None:
        print(f"skipped: {MISSING} is not installed (examples/exudyn_side_by_side.sh installs "
              "exudyn==1.13.6 and numpy into a virtual environment)")
        return 0
    side = [os.path.join(a.target, "examples", "side_by_side"), repr(a.rpm), str(a.steps), str(a.repeats)]
    ours = json.loads(run(side))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "expander.toml")
        run([os.path.join(a.target, "expander"), "export", "--rpm", repr(a.rpm), "--no-steam",
             "--steps", str(a.steps), "--out", path])
        with open(path, "rb") as f:
            model = tomllib.load(f)
    machine = Machine(model, ours)
    omega = ours["omega_rad_s"]
    period = 2 * math.pi / omega
    print(f"expander, {a.rpm:g} rpm, no steam, {a.steps} steps a revolution; Exudyn "
          f"{exu.__version__}, {a.solver}; medians of {a.repeats} revolutions, set-up included")
    data = None
    ratios = []
    for k in range(a.rounds):
        # Each round times ours, then Exudyn, so that a change of the
        # machine's load shows as rounds that disagree.
        mine = ours if k == 0 else json.loads(run(side))
        times = []
        for _ in range(a.repeats):
            started = time.perf_counter()
            mbs, sensors = build(exu, machine, omega, a.steps)
            built, cpu = time.perf_counter(), time.thread_time()
            mbs.Assemble()
            exu.SolveDynamic(mbs, settings(exu, period, a.steps, a.solver))
            solved, cpu = time.perf_counter(), time.thread_time() - cpu
            times.append((solved - built, cpu, solved - started))
            if data is None:
                data = {name: mbs.GetSensorStoredData(s)[:, 1:4] @ r.T for name, (s, r) in sensors.items()}
        wall, cpu, total = (statistics.median(t[i] for t in times) for i in range(3))
        ours_cpu = mine["revolution_cpu_s_median"] or mine["revolution_s_median"]
        ratios.append(cpu / ours_cpu)
        print(f"  round {k + 1}: processor time ours {ours_cpu * 1e3:.2f} ms, Exudyn {cpu * 1e3:.2f} ms "
              f"(Assemble and SolveDynamic): {cpu / ours_cpu:.2f}x; wall time "
              f"{mine['revolution_s_median'] * 1e3:.2f} ms against {wall * 1e3:.2f} ms "
              f"({total * 1e3:.2f} ms with building the system in Python)")
    print(f"ratio Exudyn / ours in processor time: {min(ratios):.2f}x to {max(ratios):.2f}x over "
          f"{a.rounds} rounds (median {statistics.median(ratios):.2f}x)")
    worst = 0.0
    for name in COMPARED:
        f_ours = np.array(ours["joints"][name]["force_on_i_w_n"])
        f_theirs = data[name][: len(f_ours)]
        # Both are the force ON the joint's first body BY its second.
        diff = np.linalg.norm(f_ours - f_theirs, axis=1)
        peak = np.linalg.norm(f_ours, axis=1).max()
        settled = diff[STARTUP:].max() / peak
        start = diff[:STARTUP].max() / peak
        worst = max(worst, settled)
        print(f"  {name}: peak {peak:.3f} N, largest difference from step {STARTUP} on "
              f"{diff[STARTUP:].max():.3e} N ({settled:.2e} of the peak; {start:.2e} in Exudyn's "
              f"first {STARTUP} steps)")
    if worst > TOLERANCE:
        fail(f"the reactions differ by {worst:.2e} of their peak from step {STARTUP} on, more than {TOLERANCE:g}: "
             "the two models are not the same problem")
    print(f"same problem: the compared reactions agree to {worst:.2e} of their peaks from step "
          f"{STARTUP} on (tolerance {TOLERANCE:g})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
