"""ranotor: the Ranotor multibody constraint solver from Python.

* :class:`ModelBuilder` builds a mechanism (bodies, markers, every joint kind,
  drivers, forces, friction) into a :class:`Model`, which is a model file
  (``Model.to_text()``, :func:`load`) and runs the library's analyses:
  assembly, kinematics and inverse dynamics (over a grid or a list of
  times), sensitivities, forward dynamics, equilibrium, modes. Each returns
  a :class:`Table` (numpy, the CSV's column names).
* :mod:`ranotor.expander`: the Ranotor steam expander (a revolution, the
  paper's cases, sweeps, sensitivities, tribology, free running,
  optimisation).

Errors are :class:`RanotorError` s: :class:`ModelError`,
:class:`ParameterError`, :class:`AssemblyError`, :class:`RedundancyError`,
:class:`IntegrationError`, :class:`SolverError`. Ctrl-C during a run
raises ``KeyboardInterrupt``.
"""

from ._native import (
    AssemblyError,
    IntegrationError,
    ModelError,
    ParameterError,
    RanotorError,
    RedundancyError,
    SolverError,
    __version__,
)
from ._table import SweepTable, Table
from .model import (
    PAIR_JOINTS,
    BodyId,
    DriverId,
    ForceId,
    Handle,
    JointId,
    MarkerId,
    Model,
    ModelBuilder,
    axes,
    axis_angle,
    constant_velocity,
    dormand_prince,
    friction,
    generalized_alpha,
    harmonic,
    load,
    parse,
    polynomial,
    rk4,
    table_motion,
    z_axis,
)
from . import expander

__all__ = [
    "AssemblyError", "IntegrationError", "ModelError", "ParameterError", "RanotorError", "RedundancyError",
    "SolverError", "SweepTable", "Table", "PAIR_JOINTS", "BodyId", "DriverId", "ForceId", "Handle", "JointId",
    "MarkerId", "Model", "ModelBuilder", "axes", "axis_angle", "constant_velocity", "dormand_prince", "friction",
    "generalized_alpha", "harmonic", "load", "parse", "polynomial", "rk4", "table_motion", "z_axis", "expander",
    "__version__",
]
