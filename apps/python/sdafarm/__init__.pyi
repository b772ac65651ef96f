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
    events: int
    samples: List[Dict[str, Any]]

def check_scene(file: str) -> str: ...
def plan(scene_file: str, policy: str = ..., workers: int = ..., **options: Any) -> Plan: ...
def predict(scene_file: str, active: str, engine: str = ..., samples: int = ...,
            pose_noise: Tuple[float, float] = ..., seed: int = ...) -> Prediction: ...
def generate(output: str, kind: str = ..., objects: int = ..., seed: int = ..., engine: str = ...) -> str: ...

class ServiceError(Exception):
    reply: Dict[str, Any]
    def __init__(self, message: str, reply: Dict[str, Any]) -> None: ...

@dataclass
class Choice:
    object: str
    predicted: Optional[float]
    grasp: Optional[str]

@dataclass
class Reply:
    status: str
    next_removal: Optional[str]
    grasp: Optional[str]
    choices: List[Choice]
    order: List[Tuple[str, Optional[float]]]
    plan_status: Optional[str]
    lower_bound: Optional[float]
    gap: Optional[float]
    left: List[Tuple[str, str, str]]
    simulations: int
    reused: int
    planning_time: float
    document: Dict[str, Any]

Pose = Tuple[Tuple[float, float, float], Tuple[float, float, float, float]]

class Client:
    def __init__(self, lcm_url: str, farm_id: str = ..., farm_key: str = ...) -> None: ...
    def plan(self, scene_file: str, perceived: Optional[Dict[str, Pose]] = ..., settle: bool = ...,
             policy: str = ..., time_limit: float = ..., gap: float = ..., engine: str = ...,
             timeout: float = ...) -> Reply: ...
