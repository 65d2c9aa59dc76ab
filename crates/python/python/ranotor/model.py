"""Mechanisms from Python: a model builder with the names of the Rust
``ModelBuilder`` (bodies, markers, every joint kind, drivers, forces, joint
friction), typed handles, and the analyses of model files.

A built :class:`Model` is a model file (the ``mbs`` schema,
``docs/model-files.md``): ``Model.to_text()`` writes it, :func:`load`
reads one, and every analysis runs it through the library. SI units
throughout (m, kg, s, rad, N); vectors end in their frame (world for body
poses, the body's frame for marker positions).
"""

from __future__ import annotations

import copy
import json
import math
import numbers
import os
import re
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import ModelError, ParameterError
from ._progress import ProgressArg, progress_for
from ._table import Table

Vector = Sequence[float]

#: Two-marker joint kinds: name -> the coordinates they offer.
PAIR_JOINTS: Dict[str, Tuple[str, ...]] = {
    "ball": (),
    "revolute": ("rotation",),
    "prismatic": ("translation",),
    "universal": ("rotation_j", "rotation_i"),
    "cylindrical": ("rotation", "translation"),
    "fixed": (),
    "planar": ("x", "y", "rotation"),
    "in_line": ("translation",),
    "in_plane": ("x", "y"),
    "orientation": (),
    "parallel_axes": ("rotation",),
    "perpendicular": (),
}


# --- typed handles -----------------------------------------------------------

class Handle:
    """A named element of one model; each kind has its own class."""

    kind = "element"

    def __init__(self, owner: int, name: str) -> None:
        self._owner = owner
        self.name = name

    def __repr__(self) -> str:
        return "%s(%r)" % (type(self).__name__, self.name)

    def __eq__(self, other: object) -> bool:
        return type(self) is type(other) and self._owner == other._owner and self.name == other.name  # type: ignore[attr-defined]

    def __hash__(self) -> int:
        return hash((type(self).__name__, self._owner, self.name))


class BodyId(Handle):
    """A body (the ground included)."""
    kind = "body"


class MarkerId(Handle):
    """A marker: a frame fixed on a body."""
    kind = "marker"


class JointId(Handle):
    """A joint, gear or coupler."""
    kind = "joint"


class DriverId(Handle):
    """A driver: a prescribed joint coordinate."""
    kind = "driver"


class ForceId(Handle):
    """An applied force law."""
    kind = "force"


# --- value checks ------------------------------------------------------------

def _number(what: str, value: Any, positive: bool = False, nonnegative: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError("%s must be a real number, got %s" % (what, type(value).__name__))
    x = float(value)
    if not math.isfinite(x):
        raise ParameterError("%s must be finite, got %r" % (what, x))
    if positive and not x > 0:
        raise ParameterError("%s must be positive, got %r" % (what, x))
    if nonnegative and not x >= 0:
        raise ParameterError("%s must not be negative, got %r" % (what, x))
    return x


def _vector(what: str, value: Any, n: int = 3) -> List[float]:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise TypeError("%s must be a sequence of %d numbers, got %s" % (what, n, type(value).__name__))
    if len(value) != n:
        raise ParameterError("%s must have %d components, got %d" % (what, n, len(value)))
    return [_number("%s[%d]" % (what, k), v) for k, v in enumerate(value)]


def _name(what: str, value: Any) -> str:
    if not isinstance(value, str):
        raise TypeError("%s must be a string, got %s" % (what, type(value).__name__))
    if not value:
        raise ModelError("%s must not be empty" % what)
    return value


def _orientation(what: str, o: Any) -> Optional[Dict[str, Any]]:
    """An orientation: None (identity), a quaternion [w, x, y, z], or a dict of
    the schema (``{"z_axis": [...]}``, ``{"axis_angle": {"axis": .., "angle": ..}}``,
    ``{"axes": {"z": .., "x": ..}}``)."""
    if o is None:
        return None
    if isinstance(o, dict):
        return copy.deepcopy(o)
    return {"quaternion": _vector(what, o, 4)}


def z_axis(axis: Vector) -> Dict[str, Any]:
    """An orientation whose z axis is ``axis`` (in the parent frame)."""
    return {"z_axis": _vector("z_axis", axis)}


def axis_angle(axis: Vector, angle: float) -> Dict[str, Any]:
    """A rotation by ``angle`` [rad] about ``axis``."""
    return {"axis_angle": {"axis": _vector("axis", axis), "angle": _number("angle", angle)}}


def axes(z: Vector, x: Vector) -> Dict[str, Any]:
    """An orientation from its z axis and a vector in its xz plane."""
    return {"axes": {"z": _vector("z", z), "x": _vector("x", x)}}


# --- motions, friction, integrators -----------------------------------------

def constant_velocity(rate: float, initial: float = 0.0) -> Dict[str, Any]:
    """q(t) = initial + rate t (``MotionProfile::ConstantVelocity``)."""
    return {"type": "constant_speed", "initial": _number("initial", initial), "rate": _number("rate", rate)}


def polynomial(coefficients: Sequence[float]) -> Dict[str, Any]:
    """q(t) = c0 + c1 t + c2 t^2 + ..."""
    return {"type": "polynomial", "coefficients": [_number("coefficients[%d]" % k, c) for k, c in enumerate(coefficients)]}


def harmonic(amplitude: float, omega: float, mean: float = 0.0, phase: float = 0.0) -> Dict[str, Any]:
    """q(t) = mean + amplitude sin(omega t + phase)."""
    return {"type": "harmonic", "mean": _number("mean", mean), "amplitude": _number("amplitude", amplitude),
            "omega": _number("omega", omega), "phase": _number("phase", phase)}


def table_motion(time: Sequence[float], value: Sequence[float]) -> Dict[str, Any]:
    """q(t) a natural cubic spline through (time, value)."""
    return {"type": "table", "time": [_number("time", t) for t in time], "value": [_number("value", v) for v in value]}


def rk4(step: float) -> Dict[str, Any]:
    """Classical Runge-Kutta of order 4, fixed ``step`` [s]."""
    return {"method": "rk4", "step": _number("step", step, positive=True)}


def dormand_prince(rtol: float = 1e-8, atol_length: float = 1e-10, atol_angle: float = 1e-10,
                   initial_step: float = 1e-4, min_step: float = 1e-12) -> Dict[str, Any]:
    """Dormand-Prince 5(4) with error control (``atol_length`` relative to the model's size)."""
    return {"method": "dormand_prince", "rtol": _number("rtol", rtol), "atol_length": _number("atol_length", atol_length),
            "atol_angle": _number("atol_angle", atol_angle), "initial_step": _number("initial_step", initial_step),
            "min_step": _number("min_step", min_step)}


def generalized_alpha(step: float, spectral_radius: float = 0.8, rtol: Optional[float] = None,
                      newton: str = "modified") -> Dict[str, Any]:
    """Implicit generalized-alpha; fixed ``step`` [s], or adaptive from it when ``rtol`` is given."""
    spec: Dict[str, Any] = {"method": "generalized_alpha", "step": _number("step", step, positive=True),
                            "spectral_radius": _number("spectral_radius", spectral_radius),
                            "newton": _name("newton", newton)}
    if rtol is not None:
        spec["error_control"] = {"rtol": _number("rtol", rtol, positive=True)}
    return spec


def friction(mu_static: float, transition_speed: float, mu_dynamic: Optional[float] = None,
             contact: Optional[str] = None, preload: float = 0.0, radius: Optional[float] = None,
             length: Optional[float] = None, contact_length: Optional[float] = None,
             sliding_arm: Optional[float] = None) -> Dict[str, Any]:
    """A joint's friction (``JointFriction``): regularised Coulomb with the
    given contact geometry (pin, sleeve, ball, loaded_ball, slider, mesh)."""
    f: Dict[str, Any] = {"mu_static": _number("mu_static", mu_static, nonnegative=True),
                         "transition_speed_mps": _number("transition_speed", transition_speed)}
    if mu_dynamic is not None:
        f["mu_dynamic"] = _number("mu_dynamic", mu_dynamic, nonnegative=True)
    if contact is not None:
        f["contact"] = _name("contact", contact)
    if preload:
        f["preload_n"] = _number("preload", preload)
    for key, v in (("radius_m", radius), ("length_m", length), ("contact_length_m", contact_length),
                   ("sliding_arm_m", sliding_arm)):
        if v is not None:
            f[key] = _number(key, v)
    return f


# --- the builder -------------------------------------------------------------

class ModelBuilder:
    """Builds a model: ``add_body``, ``add_marker``, one method per joint kind
    (``revolute``, ``ball``, ... as in the Rust builder), ``gear``,
    ``coupler``, ``rack_and_pinion``, ``screw``, ``differential``,
    ``add_driver``, ``add_friction``, the force laws, then ``build()``."""

    def __init__(self, name: str = "model") -> None:
        self._file: Dict[str, Any] = {"name": _name("name", name), "bodies": [], "markers": [], "joints": [],
                                      "drivers": [], "forces": []}
        self._id = id(self)
        self._names: Dict[str, Dict[str, Handle]] = {k: {} for k in ("body", "marker", "joint", "driver", "force")}
        self.ground = BodyId(self._id, "ground")
        self._names["body"]["ground"] = self.ground

    # handles
    def _new(self, cls, name: str) -> Handle:
        name = _name("%s name" % cls.kind, name)
        if name in self._names[cls.kind]:
            raise ModelError("duplicate %s name '%s'" % (cls.kind, name))
        return cls(self._id, name)

    def _append(self, key: str, h: Handle, spec: Dict[str, Any]) -> None:
        # The name is taken only once its element is complete, so that a
        # refused call leaves the builder as it was.
        self._names[h.kind][h.name] = h
        self._file[key].append(spec)

    def _ref(self, cls, value: Any, what: str) -> str:
        if not isinstance(value, cls):
            raise TypeError("%s must be a %s (from this builder), got %s" % (what, cls.__name__, type(value).__name__))
        if value._owner != self._id:
            raise ModelError("%s %s '%s' belongs to another model than '%s'" % (what, cls.kind, value.name, self._file["name"]))
        return value.name

    def gravity(self, gravity_w: Vector) -> "ModelBuilder":
        """Gravity acceleration in world components [m/s^2]."""
        self._file["gravity"] = _vector("gravity", gravity_w)
        return self

    def add_body(self, name: str, mass: float, inertia: Optional[Vector] = None, position: Vector = (0, 0, 0),
                 orientation: Any = None, velocity: Vector = (0, 0, 0), angular_velocity: Vector = (0, 0, 0),
                 inertia_tensor: Optional[Sequence[Vector]] = None) -> BodyId:
        """A body: mass [kg], principal moments about its centre of mass [kg m^2]
        (or a full ``inertia_tensor``), a rough pose (``position`` of the centre
        of mass in world, ``orientation``), its velocity in world and angular
        velocity in the body's frame."""
        h = self._new(BodyId, name)
        spec: Dict[str, Any] = {"name": h.name, "mass": _number("body '%s': mass" % h.name, mass, nonnegative=True),
                                "position": _vector("body '%s': position" % h.name, position)}
        if inertia is not None:
            spec["inertia"] = _vector("body '%s': inertia" % h.name, inertia)
        if inertia_tensor is not None:
            spec["inertia_tensor"] = [_vector("body '%s': inertia_tensor" % h.name, r) for r in inertia_tensor]
        o = _orientation("body '%s': orientation" % h.name, orientation)
        if o is not None:
            spec["orientation"] = o
        spec["velocity"] = _vector("body '%s': velocity" % h.name, velocity)
        spec["angular_velocity"] = _vector("body '%s': angular_velocity" % h.name, angular_velocity)
        self._append("bodies", h, spec)
        return h  # type: ignore[return-value]

    def add_marker(self, name: str, body: BodyId, position_b: Vector = (0, 0, 0), rot_bm: Any = None) -> MarkerId:
        """A marker on ``body`` at ``position_b`` (from the centre of mass, body
        frame; on the ground the world position), oriented by ``rot_bm``."""
        h = self._new(MarkerId, name)
        spec: Dict[str, Any] = {"name": h.name, "body": self._ref(BodyId, body, "marker '%s': body" % h.name),
                                "position": _vector("marker '%s': position" % h.name, position_b)}
        o = _orientation("marker '%s': orientation" % h.name, rot_bm)
        if o is not None:
            spec["orientation"] = o
        self._append("markers", h, spec)
        return h  # type: ignore[return-value]

    def add_axis_marker(self, name: str, body: BodyId, position_b: Vector, z_axis_b: Vector) -> MarkerId:
        """A marker whose z axis is ``z_axis_b`` (body frame)."""
        return self.add_marker(name, body, position_b, z_axis(z_axis_b))

    def add_joint(self, kind: str, name: str, marker_i: MarkerId, marker_j: MarkerId,
                  friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A two-marker joint of ``kind`` (one of ``PAIR_JOINTS``) between
        marker i (on body i) and marker j; its reaction is the action ON
        body i BY body j."""
        if kind not in PAIR_JOINTS:
            raise ModelError("unknown joint kind '%s'; kinds are: %s" % (kind, ", ".join(PAIR_JOINTS)))
        h = self._new(JointId, name)
        spec: Dict[str, Any] = {"type": kind, "name": h.name,
                                "marker_i": self._ref(MarkerId, marker_i, "joint '%s': marker_i" % h.name),
                                "marker_j": self._ref(MarkerId, marker_j, "joint '%s': marker_j" % h.name)}
        if friction is not None:
            spec["friction"] = dict(friction)
        self._append("joints", h, spec)
        return h  # type: ignore[return-value]

    def ball(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A ball joint: 3 equations: the origins coincide; rotations free."""
        return self.add_joint("ball", name, marker_i, marker_j, friction)

    def revolute(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A revolute joint: 5 equations; free: rotation about z_j (coordinate `rotation`)."""
        return self.add_joint("revolute", name, marker_i, marker_j, friction)

    def prismatic(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A prismatic joint: 5 equations; free: translation along z_j (`translation`)."""
        return self.add_joint("prismatic", name, marker_i, marker_j, friction)

    def universal(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A universal joint: 4 equations; free: `rotation_j`, `rotation_i` (arms z_i, z_j)."""
        return self.add_joint("universal", name, marker_i, marker_j, friction)

    def cylindrical(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A cylindrical joint: 4 equations; free: `rotation`, `translation` along z_j."""
        return self.add_joint("cylindrical", name, marker_i, marker_j, friction)

    def fixed(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A fixed joint: 6 equations; nothing free."""
        return self.add_joint("fixed", name, marker_i, marker_j, friction)

    def planar(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A planar joint: 3 equations; free: `x`, `y`, `rotation` in the xy plane of j."""
        return self.add_joint("planar", name, marker_i, marker_j, friction)

    def in_line(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A in-line joint: 2 equations: origin i on the z axis of j (`translation`)."""
        return self.add_joint("in_line", name, marker_i, marker_j, friction)

    def in_plane(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A in-plane joint: 1 equation: origin i in the xy plane of j (`x`, `y`)."""
        return self.add_joint("in_plane", name, marker_i, marker_j, friction)

    def orientation(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A orientation joint: 3 equations: the frames parallel; translations free."""
        return self.add_joint("orientation", name, marker_i, marker_j, friction)

    def parallel_axes(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A parallel-axes joint: 2 equations: z_i parallel to z_j (`rotation`)."""
        return self.add_joint("parallel_axes", name, marker_i, marker_j, friction)

    def perpendicular(self, name: str, marker_i: MarkerId, marker_j: MarkerId,
            friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A perpendicular joint: 1 equation: z_i perpendicular to z_j."""
        return self.add_joint("perpendicular", name, marker_i, marker_j, friction)

    def gear(self, name: str, carrier_axis_1: MarkerId, gear_1: MarkerId, carrier_axis_2: MarkerId,
             gear_2: MarkerId, pitch_point: Vector, friction: Optional[Dict[str, Any]] = None) -> JointId:
        """A gear pair on a carrier: each gear's marker and its carrier axis
        marker, the pitch point (carrier-1 body frame); its multiplier is the tooth force."""
        h = self._new(JointId, name)
        spec = {"type": "gear", "name": h.name,
                "carrier_axis_1": self._ref(MarkerId, carrier_axis_1, "gear '%s': carrier_axis_1" % h.name),
                "gear_1": self._ref(MarkerId, gear_1, "gear '%s': gear_1" % h.name),
                "carrier_axis_2": self._ref(MarkerId, carrier_axis_2, "gear '%s': carrier_axis_2" % h.name),
                "gear_2": self._ref(MarkerId, gear_2, "gear '%s': gear_2" % h.name),
                "pitch_point": _vector("gear '%s': pitch_point" % h.name, pitch_point)}
        if friction is not None:
            spec["friction"] = dict(friction)
        self._append("joints", h, spec)
        return h  # type: ignore[return-value]

    def coupler(self, name: str, terms: Sequence[Tuple[JointId, Optional[str], float]], offset: float = 0.0) -> JointId:
        """sum of coefficient x coordinate + offset = 0 over ``terms`` of
        (joint, coordinate or None for its only one, coefficient)."""
        h = self._new(JointId, name)
        ts = []
        for k, t in enumerate(terms):
            joint, coordinate, coefficient = t
            term = {"joint": self._ref(JointId, joint, "coupler '%s': terms[%d].joint" % (h.name, k)),
                    "coefficient": _number("coupler '%s': terms[%d].coefficient" % (h.name, k), coefficient)}
            if coordinate is not None:
                term["coordinate"] = _name("coordinate", coordinate)
            ts.append(term)
        self._append("joints", h, {"type": "coupler", "name": h.name, "terms": ts, "offset": _number("offset", offset)})
        return h  # type: ignore[return-value]

    def rack_and_pinion(self, name: str, rack: JointId, pinion: JointId, pitch_radius: float) -> JointId:
        """Rack translation = pitch_radius x pinion rotation (a prismatic and a revolute joint)."""
        h = self._new(JointId, name)
        self._append("joints", h, {"type": "rack_and_pinion", "name": h.name,
                                     "rack": self._ref(JointId, rack, "rack_and_pinion '%s': rack" % h.name),
                                     "pinion": self._ref(JointId, pinion, "rack_and_pinion '%s': pinion" % h.name),
                                     "pitch_radius": _number("pitch_radius", pitch_radius)})
        return h  # type: ignore[return-value]

    def screw(self, name: str, joint: JointId, lead: float) -> JointId:
        """A cylindrical joint's translation = lead x rotation / (2 pi)."""
        h = self._new(JointId, name)
        self._append("joints", h, {"type": "screw", "name": h.name,
                                     "joint": self._ref(JointId, joint, "screw '%s': joint" % h.name),
                                     "lead": _number("lead", lead)})
        return h  # type: ignore[return-value]

    def differential(self, name: str, output_a: JointId, output_b: JointId, carrier: JointId) -> JointId:
        """Carrier rotation = mean of the two outputs' rotations."""
        h = self._new(JointId, name)
        self._append("joints", h, {"type": "differential", "name": h.name,
                                     "output_a": self._ref(JointId, output_a, "differential '%s': output_a" % h.name),
                                     "output_b": self._ref(JointId, output_b, "differential '%s': output_b" % h.name),
                                     "carrier": self._ref(JointId, carrier, "differential '%s': carrier" % h.name)})
        return h  # type: ignore[return-value]

    def add_friction(self, joint: JointId, friction: Dict[str, Any]) -> JointId:
        """Puts friction (see :func:`friction`) on a joint or gear."""
        name = self._ref(JointId, joint, "friction: joint")
        for spec in self._file["joints"]:
            if spec["name"] == name:
                if spec["type"] not in PAIR_JOINTS and spec["type"] != "gear":
                    raise ModelError("joint '%s' is a %s: friction fits two-marker joints and gears" % (name, spec["type"]))
                spec["friction"] = dict(friction)
        return joint

    def add_driver(self, name: str, joint: JointId, coordinate: Optional[str], motion: Dict[str, Any]) -> DriverId:
        """Prescribes ``coordinate`` of ``joint`` (None: its only one) over time
        with ``motion`` (:func:`constant_velocity`, :func:`polynomial`,
        :func:`harmonic`, :func:`table_motion`)."""
        h = self._new(DriverId, name)
        spec: Dict[str, Any] = {"name": h.name, "joint": self._ref(JointId, joint, "driver '%s': joint" % h.name),
                                "motion": dict(motion)}
        if coordinate is not None:
            spec["coordinate"] = _name("coordinate", coordinate)
        self._append("drivers", h, spec)
        return h  # type: ignore[return-value]

    def spring_damper(self, name: str, marker_i: MarkerId, marker_j: MarkerId, stiffness: float,
                      free_length: float, damping: float = 0.0) -> ForceId:
        """A spring-damper between two markers' origins [N/m, m, N s/m]."""
        h = self._new(ForceId, name)
        self._append("forces", h, {"type": "spring_damper", "name": h.name,
                                     "marker_i": self._ref(MarkerId, marker_i, "force '%s': marker_i" % h.name),
                                     "marker_j": self._ref(MarkerId, marker_j, "force '%s': marker_j" % h.name),
                                     "stiffness": _number("stiffness", stiffness), "damping": _number("damping", damping),
                                     "free_length": _number("free_length", free_length)})
        return h  # type: ignore[return-value]

    def constant_load(self, name: str, marker: MarkerId, force: Vector = (0, 0, 0), torque: Vector = (0, 0, 0),
                      frame: str = "world") -> ForceId:
        """A constant force [N] and torque [N m] at a marker, in world or marker components."""
        h = self._new(ForceId, name)
        self._append("forces", h, {"type": "constant", "name": h.name,
                                     "marker": self._ref(MarkerId, marker, "force '%s': marker" % h.name),
                                     "frame": frame, "force": _vector("force", force), "torque": _vector("torque", torque)})
        return h  # type: ignore[return-value]

    def harmonic_load(self, name: str, marker: MarkerId, omega: float, amplitude_force: Vector = (0, 0, 0),
                      amplitude_torque: Vector = (0, 0, 0), mean_force: Vector = (0, 0, 0),
                      mean_torque: Vector = (0, 0, 0), phase: float = 0.0, frame: str = "world") -> ForceId:
        """mean + amplitude sin(omega t + phase), at a marker."""
        h = self._new(ForceId, name)
        self._append("forces", h, {"type": "harmonic", "name": h.name,
                                     "marker": self._ref(MarkerId, marker, "force '%s': marker" % h.name), "frame": frame,
                                     "mean_force": _vector("mean_force", mean_force), "mean_torque": _vector("mean_torque", mean_torque),
                                     "amplitude_force": _vector("amplitude_force", amplitude_force),
                                     "amplitude_torque": _vector("amplitude_torque", amplitude_torque),
                                     "omega": _number("omega", omega), "phase": _number("phase", phase)})
        return h  # type: ignore[return-value]

    def time_table_load(self, name: str, marker: MarkerId, x: Sequence[float], y: Sequence[float],
                        force: Vector = (0, 0, 0), torque: Vector = (0, 0, 0), frame: str = "world",
                        interpolation: str = "cubic_spline", periodic: bool = False) -> ForceId:
        """(force, torque) scaled by a table of time."""
        h = self._new(ForceId, name)
        self._append("forces", h, {"type": "time_table", "name": h.name,
                                     "marker": self._ref(MarkerId, marker, "force '%s': marker" % h.name), "frame": frame,
                                     "force": _vector("force", force), "torque": _vector("torque", torque),
                                     "table": {"x": [_number("x", v) for v in x], "y": [_number("y", v) for v in y],
                                               "interpolation": interpolation, "periodic": bool(periodic)}})
        return h  # type: ignore[return-value]

    def coordinate_table_load(self, name: str, joint: JointId, x: Sequence[float], y: Sequence[float],
                              coordinate: Optional[str] = None, marker: Optional[MarkerId] = None,
                              force: Optional[Vector] = None, torque: Optional[Vector] = None, frame: str = "world",
                              interpolation: str = "cubic_spline", periodic: bool = False) -> ForceId:
        """A load tabulated against a joint coordinate: along the coordinate
        itself, or (force, torque) at ``marker``."""
        h = self._new(ForceId, name)
        spec: Dict[str, Any] = {"type": "coordinate_table", "name": h.name,
                                "joint": self._ref(JointId, joint, "force '%s': joint" % h.name), "frame": frame,
                                "table": {"x": [_number("x", v) for v in x], "y": [_number("y", v) for v in y],
                                          "interpolation": interpolation, "periodic": bool(periodic)}}
        if coordinate is not None:
            spec["coordinate"] = coordinate
        if marker is not None:
            spec["marker"] = self._ref(MarkerId, marker, "force '%s': marker" % h.name)
        if force is not None:
            spec["force"] = _vector("force", force)
        if torque is not None:
            spec["torque"] = _vector("torque", torque)
        self._append("forces", h, spec)
        return h  # type: ignore[return-value]

    def build(self) -> "Model":
        """The model, checked by the library (names, values, degrees of freedom)."""
        return Model(copy.deepcopy(self._file))


# --- outputs and analyses ----------------------------------------------------

def _names(items: Iterable[Any]) -> List[str]:
    out = []
    for x in items:
        if isinstance(x, Handle):
            out.append(x.name)
        elif isinstance(x, str):
            out.append(x)
        else:
            raise TypeError("an output names an element by its handle or name, got %s" % type(x).__name__)
    return out


def _grid(start: float, end: float, steps: int) -> Dict[str, Any]:
    if isinstance(steps, bool) or not isinstance(steps, numbers.Integral):
        raise TypeError("steps must be an integer, got %s" % type(steps).__name__)
    return {"start": _number("start", start), "end": _number("end", end), "steps": int(steps)}


class Model:
    """A mechanism: a model file held as data, checked by the library when
    made. Analyses return :class:`Table` s with the CSV's column names."""

    def __init__(self, file: Dict[str, Any]) -> None:
        self._file = file
        self.report_text, self.report = _native.model_check(json.dumps(self._json_ready()), "json")

    @property
    def name(self) -> str:
        return self._file["name"]

    def _json_ready(self) -> Dict[str, Any]:
        f = {k: v for k, v in self._file.items() if v not in ([], {}, None)}
        return f

    def check(self) -> Dict[str, Any]:
        """Degrees of freedom, redundant equations (as ``mbs check``)."""
        return dict(self.report)

    def to_dict(self) -> Dict[str, Any]:
        """The model file as plain data (the ``mbs`` schema)."""
        return copy.deepcopy(self._json_ready())

    def to_text(self, format: str = "toml") -> str:
        """The model file's text, TOML or JSON (as written by the library)."""
        return _native.model_convert(json.dumps(self._json_ready()), "json", format)

    def save(self, path: Union[str, os.PathLike]) -> None:
        """Writes the model file (the format from the name: .toml or .json),
        all or nothing (a temporary file renamed into place)."""
        path = os.fspath(path)
        fmt = _format_of(path)
        text = self.to_text(fmt)
        tmp = path + ".partial"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)

    def outputs(self, reactions: Iterable[Any] = (), coordinates: Iterable[Any] = (),
                driver_efforts: Iterable[Any] = (), body_poses: Iterable[Any] = (),
                body_velocities: Iterable[Any] = (), relative_motion: Iterable[Any] = (),
                friction: Iterable[Any] = (), energies: bool = False,
                sensors: Iterable[Dict[str, Any]] = ()) -> "Model":
        """A copy of the model whose tables hold these columns. A reaction is a
        joint (world components) or (joint, frame) with frame one of world,
        body_i, body_j, marker_i, marker_j."""
        rs = []
        for r in reactions:
            if isinstance(r, tuple):
                rs.append({"joint": _names([r[0]])[0], "frame": r[1]})
            else:
                rs.append({"joint": _names([r])[0]})
        out: Dict[str, Any] = {"reactions": rs, "coordinates": _names(coordinates),
                               "driver_efforts": _names(driver_efforts), "body_poses": _names(body_poses),
                               "body_velocities": _names(body_velocities), "relative_motion": _names(relative_motion),
                               "friction": _names(friction), "energies": bool(energies), "sensors": list(sensors)}
        f = copy.deepcopy(self._file)
        f["outputs"] = {k: v for k, v in out.items() if v}
        # The file's plots name the file's columns.
        f.pop("plots", None)
        return Model(f)

    def _run(self, analysis: Dict[str, Any], progress: ProgressArg) -> Table:
        f = self._json_ready()
        f["analyses"] = [analysis]
        f.pop("plots", None)
        with progress_for("%s: %s" % (self.name, analysis["name"]), progress) as p:
            ((name, kind, columns, values, facts),) = _native.model_run(json.dumps(f), "json", None, p)
        return Table(name, kind, columns, values, json.loads(facts))

    def assemble(self, time: float = 0.0, redundancy: str = "error", progress: ProgressArg = None) -> Table:
        """Assembles the mechanism at ``time``: one row."""
        return self._run({"type": "assemble", "name": "assemble", "time": _number("time", time),
                          "redundancy": redundancy}, progress)

    def kinematics(self, end: Optional[float] = None, steps: Optional[int] = None, start: float = 0.0,
                   redundancy: str = "error", progress: ProgressArg = None,
                   times: Optional[Sequence[float]] = None) -> Table:
        """Positions and velocities of a mechanism its drivers hold, at
        ``steps + 1`` times from ``start`` to ``end`` [s], or at each of
        ``times`` (ascending, any spacing; then no ``end`` or ``steps``)."""
        if times is not None:
            return self._at("kinematics", times, (end, steps), redundancy, progress)
        return self._run({"type": "kinematics", "name": "kinematics", "time": _grid(start, end, steps),
                          "redundancy": redundancy}, progress)

    def inverse_dynamics(self, end: Optional[float] = None, steps: Optional[int] = None, start: float = 0.0,
                         redundancy: str = "error", progress: ProgressArg = None,
                         times: Optional[Sequence[float]] = None) -> Table:
        """Reactions and driver efforts of a driven mechanism over time
        (``inverse_dynamics_over_time``): ``steps + 1`` rows from ``start``
        to ``end`` [s], or one row at each of ``times`` (ascending, any
        spacing; then no ``end`` or ``steps``)."""
        if times is not None:
            return self._at("inverse_dynamics", times, (end, steps), redundancy, progress)
        return self._run({"type": "inverse_dynamics", "name": "inverse_dynamics", "time": _grid(start, end, steps),
                          "redundancy": redundancy}, progress)

    def _at(self, kind: str, times: Any, grid: Tuple[Any, Any], redundancy: str, progress: ProgressArg) -> Table:
        if grid != (None, None):
            raise TypeError("%s: give either times or end and steps, not both" % kind)
        t = _times(times)
        f = self._json_ready()
        f.pop("plots", None)
        with progress_for("%s: %s" % (self.name, kind), progress) as p:
            name, columns, values, facts = _native.model_solve_at(json.dumps(f), "json", kind, t,
                                                                   _name("redundancy", redundancy), p)
        return Table(name, kind, columns, values, json.loads(facts))

    def sensitivities(self, parameters: Sequence[Any], times: Sequence[float], redundancy: str = "error",
                      relative_step: float = 1e-3, progress: ProgressArg = None) -> Tuple[Table, Table]:
        """Inverse dynamics at ``times`` with the exact derivatives of the
        outputs (body positions and velocities, world reactions, driver
        efforts, the kinetic energy) with respect to each parameter: the
        library's sensitivity analysis (``sensitivity_step``).

        A parameter is a path into the model file's data, elements by name
        (``"bodies.rod.mass"``, ``"markers.crank_a.position[0]"``,
        ``"gravity[1]"``, ``"drivers.motor.motion.rate"``), or a tuple
        ``(name, build, value)`` with ``build(p)`` the :class:`Model` at
        ``p`` (of the same structure as this one, which is ``build(value)``).
        What the parameter moves in the model is taken from the models at
        ``p +- h``, ``p +- 2h`` (``h = relative_step |p|``, or
        ``relative_step`` at 0; fourth-order differences of the data, not
        of the motion).

        Returns (the outputs' table, the derivatives' table): columns
        ``d_<column>_d_<parameter>`` (``.``, ``[``, ``]`` of a path as
        ``_``) in the column's unit per the parameter's, every parameter
        for each column, ``time_s`` first."""
        rel = _number("relative_step", relative_step, positive=True)
        specs = []
        for k, spec in enumerate(parameters):
            if isinstance(spec, str):
                value = _path_value(self._file, spec)
                h = rel * abs(value) if value != 0 else rel
                texts = [json.dumps(_with_path(self._json_ready(), spec, value + d * h)) for d in (-2, -1, 1, 2)]
                specs.append((spec, texts, h))
            elif isinstance(spec, tuple) and len(spec) == 3 and callable(spec[1]):
                name, build, value = spec
                name = _name("parameters[%d] name" % k, name)
                value = _number("parameter '%s': value" % name, value)
                h = rel * abs(value) if value != 0 else rel
                texts = []
                for d in (-2, -1, 1, 2):
                    m = build(value + d * h)
                    if not isinstance(m, Model):
                        raise TypeError("parameter '%s': build(p) must return a Model, got %s"
                                        % (name, type(m).__name__))
                    texts.append(json.dumps(m._json_ready()))
                specs.append((name, texts, h))
            else:
                raise TypeError("parameters[%d] must be a path or a (name, build, value) tuple, got %s"
                                % (k, type(spec).__name__))
        t = _times(times)
        f = self._json_ready()
        f.pop("plots", None)
        with progress_for("%s: sensitivities" % self.name, progress) as p:
            columns, values, dcolumns, dvalues, facts = _native.model_sensitivities(
                json.dumps(f), "json", specs, t, _name("redundancy", redundancy), p)
        facts = json.loads(facts)
        return (Table("inverse_dynamics", "inverse_dynamics", columns, values, facts),
                Table("sensitivities", "sensitivities", dcolumns, dvalues, facts))

    def forward_dynamics(self, end: float, steps: int, start: float = 0.0, integrator: Optional[Dict[str, Any]] = None,
                         max_step: Optional[float] = None, max_steps: Optional[int] = None,
                         redundancy: str = "error", progress: ProgressArg = None) -> Table:
        """Forward dynamics with ``integrator`` (:func:`rk4`,
        :func:`dormand_prince`, the default, :func:`generalized_alpha`), rows
        at ``steps + 1`` output times. Ctrl-C stops it within 0.1 s (between
        steps, however far apart the rows) with ``KeyboardInterrupt``."""
        a: Dict[str, Any] = {"type": "forward_dynamics", "name": "forward_dynamics", "time": _grid(start, end, steps),
                             "redundancy": redundancy}
        if integrator is not None:
            a["integrator"] = dict(integrator)
        if max_step is not None:
            a["max_step"] = _number("max_step", max_step, positive=True)
        if max_steps is not None:
            a["max_steps"] = int(max_steps)
        return self._run(a, progress)

    def equilibrium(self, time: float = 0.0, redundancy: str = "error", max_iterations: Optional[int] = None,
                    progress: ProgressArg = None) -> Table:
        """The static equilibrium nearest the initial state, drivers held: one row."""
        a: Dict[str, Any] = {"type": "equilibrium", "name": "equilibrium", "time": _number("time", time),
                             "redundancy": redundancy}
        if max_iterations is not None:
            a["max_iterations"] = int(max_iterations)
        return self._run(a, progress)

    def modes(self, time: float = 0.0, equilibrium: bool = True, redundancy: str = "error",
              progress: ProgressArg = None) -> Table:
        """Vibration modes about the static equilibrium: one row per mode."""
        return self._run({"type": "modes", "name": "modes", "time": _number("time", time),
                          "equilibrium": bool(equilibrium), "redundancy": redundancy}, progress)

    def run(self, progress: ProgressArg = None) -> Dict[str, Table]:
        """Every analysis of the model's file, in order, by name."""
        f = self._json_ready()
        with progress_for(self.name, progress) as p:
            results = _native.model_run(json.dumps(f), "json", None, p)
        return {n: Table(n, k, c, v, json.loads(facts)) for (n, k, c, v, facts) in results}


def _times(times: Any) -> "np.ndarray":
    """Times as a 1-D float64 array (the library checks their order)."""
    if isinstance(times, (str, bytes)) or not hasattr(times, "__len__"):
        raise TypeError("times must be a sequence of numbers, got %s" % type(times).__name__)
    try:
        t = np.ascontiguousarray(times, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise TypeError("times must be a sequence of numbers: %s" % e) from None
    if t.ndim != 1:
        raise ParameterError("times must be one-dimensional, got shape %s" % (t.shape,))
    return t


def _path_tokens(path: str) -> List[Union[str, int]]:
    if not isinstance(path, str) or not path:
        raise TypeError("a parameter path must be a non-empty string, got %r" % (path,))
    tokens: List[Union[str, int]] = []
    for part in path.split("."):
        m = re.fullmatch(r"([^\[\]]+)((?:\[\d+\])*)", part)
        if m is None:
            raise ParameterError("parameter `%s`: `%s` is not a name with optional [index]es" % (path, part))
        tokens.append(m.group(1))
        tokens.extend(int(i) for i in re.findall(r"\[(\d+)\]", m.group(2)))
    return tokens


def _locate(data: Any, path: str) -> Tuple[Any, Union[str, int]]:
    """The container and key of ``path`` in a model file's data: keys of
    tables, [k] indices, and in a list of named elements the element's name."""
    node, parent, key = data, None, None
    for tok in _path_tokens(path):
        if isinstance(tok, int):
            if not isinstance(node, list) or tok >= len(node):
                raise ParameterError("parameter `%s`: no index [%d] there" % (path, tok))
            parent, key = node, tok
        elif isinstance(node, dict):
            if tok not in node:
                raise ParameterError("parameter `%s`: no field `%s`; fields are: %s"
                                     % (path, tok, ", ".join(sorted(node))))
            parent, key = node, tok
        elif isinstance(node, list):
            found = [i for i, e in enumerate(node) if isinstance(e, dict) and e.get("name") == tok]
            if not found:
                names = [e.get("name") for e in node if isinstance(e, dict) and "name" in e]
                raise ParameterError("parameter `%s`: no element named `%s`; names are: %s"
                                     % (path, tok, ", ".join(map(str, names))))
            parent, key = node, found[0]
        else:
            raise ParameterError("parameter `%s`: `%s` is a number, not a table or list" % (path, tok))
        node = parent[key]
    return parent, key  # type: ignore[return-value]


def _path_value(data: Dict[str, Any], path: str) -> float:
    parent, key = _locate(data, path)
    v = parent[key]
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise ParameterError("parameter `%s` is not a number (%s)" % (path, type(v).__name__))
    return float(v)


def _with_path(data: Dict[str, Any], path: str, value: float) -> Dict[str, Any]:
    out = copy.deepcopy(data)
    parent, key = _locate(out, path)
    parent[key] = value
    return out


def _format_of(path: str) -> str:
    if path.endswith(".toml"):
        return "toml"
    if path.endswith(".json"):
        return "json"
    raise ModelError("%s: unknown format (the name must end in .toml or .json)" % path)


def parse(text: str, format: str = "toml") -> Model:
    """A model from a model file's text."""
    if not isinstance(text, str):
        raise TypeError("text must be a string, got %s" % type(text).__name__)
    return Model(json.loads(_native.model_convert(text, format, "json")))


def load(path: Union[str, os.PathLike]) -> Model:
    """A model from a TOML or JSON model file (``docs/model-files.md``)."""
    path = os.fspath(path)
    fmt = _format_of(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    m = parse(text, fmt)
    return m
