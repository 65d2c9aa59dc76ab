"""Type stubs of the extension module (the package's public API is in
``ranotor`` and ``ranotor.expander``, which are typed Python)."""

from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

class RanotorError(Exception): ...
class ModelError(RanotorError): ...
class ParameterError(ModelError): ...
class AssemblyError(RanotorError): ...
class RedundancyError(RanotorError): ...
class IntegrationError(RanotorError): ...
class SolverError(RanotorError): ...

Progress = Optional[Callable[[int, int], None]]

def model_check(text: str, fmt: str) -> Tuple[str, Dict[str, Any]]: ...
def model_convert(text: str, from_: str, to: str) -> str: ...
def model_run(
    text: str, fmt: str, only: Optional[Sequence[str]] = ..., progress: Progress = ...
) -> List[Tuple[str, str, List[str], npt.NDArray[np.float64], str]]: ...
def expander_params(text: Optional[str] = ..., sets: Sequence[Tuple[str, float]] = ...) -> str: ...
def expander_parameter_list() -> List[Tuple[str, str, Optional[float], str, List[str]]]: ...
def expander_run(
    text: Optional[str] = ...,
    sets: Sequence[Tuple[str, float]] = ...,
    rpm: Optional[float] = ...,
    fill: Optional[float] = ...,
    no_steam: bool = ...,
    steps: Optional[int] = ...,
    progress: Progress = ...,
) -> Tuple[str, List[str], npt.NDArray[np.float64], str]: ...
def expander_sweep(
    vary: Sequence[str],
    text: Optional[str] = ...,
    sets: Sequence[Tuple[str, float]] = ...,
    steps: Optional[int] = ...,
    samples: Optional[int] = ...,
    seed: int = ...,
    threads: Optional[int] = ...,
    progress: Progress = ...,
) -> Tuple[List[str], List[Tuple[int, List[float], List[Optional[float]], Optional[str]]]]: ...
def model_solve_at(
    text: str,
    fmt: str,
    kind: str,
    times: npt.NDArray[np.float64],
    redundancy: str = ...,
    progress: Progress = ...,
) -> Tuple[str, List[str], npt.NDArray[np.float64], str]: ...
def model_sensitivities(
    text: str,
    fmt: str,
    parameters: Sequence[Tuple[str, Sequence[str], float]],
    times: npt.NDArray[np.float64],
    redundancy: str = ...,
    progress: Progress = ...,
) -> Tuple[List[str], npt.NDArray[np.float64], List[str], npt.NDArray[np.float64], str]: ...
def expander_sensitivity(
    text: Optional[str] = ...,
    sets: Sequence[Tuple[str, float]] = ...,
    rpm: Optional[float] = ...,
    fill: Optional[float] = ...,
    no_steam: bool = ...,
    steps: Optional[int] = ...,
    wrt: Optional[Sequence[str]] = ...,
    tornado: Optional[str] = ...,
    progress: Progress = ...,
) -> Tuple[List[Tuple[str, List[str], npt.NDArray[np.float64]]], str]: ...
def expander_tribology(
    text: Optional[str] = ...,
    sets: Sequence[Tuple[str, float]] = ...,
    rpm: Optional[float] = ...,
    fill: Optional[float] = ...,
    no_steam: bool = ...,
    steps: Optional[int] = ...,
    progress: Progress = ...,
) -> Tuple[List[Tuple[str, List[str], npt.NDArray[np.float64]]], str]: ...
def expander_free(
    text: Optional[str] = ...,
    sets: Sequence[Tuple[str, float]] = ...,
    fill: Optional[float] = ...,
    start_rpm: Optional[float] = ...,
    revolutions: Optional[int] = ...,
    progress: Progress = ...,
) -> Tuple[str, List[str], npt.NDArray[np.float64], str]: ...
def expander_optimize(
    minimize: Sequence[Tuple[str, float, bool]],
    vary: Sequence[Tuple[str, float, float]],
    text: Optional[str] = ...,
    sets: Sequence[Tuple[str, float]] = ...,
    rpm: Optional[float] = ...,
    fill: Optional[float] = ...,
    no_steam: bool = ...,
    steps: Optional[int] = ...,
    limits: Sequence[Tuple[str, str, float]] = ...,
    counterweights: int = ...,
    max_iterations: int = ...,
    gradient: str = ...,
    progress: Progress = ...,
) -> Tuple[str, List[Tuple[int, int, float, float, List[float]]], str]: ...
