from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Tuple

class SceneError(Exception):
    problems: List[Tuple[str, int, str, str]]
    def __init__(self, message: str, problems: List[Tuple[str, int, str, str]]) -> None: ...

@dataclass
class Step:
    object: str
    cost: Optional[float]
    simulated: bool
    status: str = ...
    grasp: str = ...
    dropped: List[str] = ...

@dataclass
class Sequence:
    order: List[str]
    cost: Optional[float]
    steps: List[Step]

@dataclass
class Plan:
    status: str
    ranked: List[Sequence]
    partial: Optional[Sequence]
    left: List[Tuple[str, str, str]]
    lower_bound: Optional[float]
    gap: Optional[float]
    exit_code: int
    report: Dict[str, Any]
    @property
    def next_removal(self) -> Optional[str]: ...

@dataclass
class Prediction:
    status: str
    accepted: bool
    cost: Optional[float]  # under the scene's cost kind; None: infinite
    costs: Dict[str, float]
    message: str
    document: Dict[str, Any]

def check_scene(file: str) -> str: ...
def plan(scene_file: str, policy: str = ..., workers: int = ..., **options: Any) -> Plan: ...
def predict(scene_file: str, active: str, engine: str = ...) -> Prediction: ...
def generate(output: str, kind: str = ..., objects: int = ..., seed: int = ..., engine: str = ...) -> str: ...
