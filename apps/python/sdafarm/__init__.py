"""sdafarm from Python: check a scene, plan the gentlest removal order, predict one removal,
generate a messy pile, and ask a running ``sda serve`` what to remove next (:class:`Client`).

Each call takes a scene file and the options of the matching command (``sda plan``,
``sda predict``, ``sda scene generate``) as keyword arguments, named as on the command line
with ``_`` for ``-``: ``plan("pile.yaml", engine="mujoco", time_limit=4)`` is
``sda plan pile.yaml --engine mujoco --time-limit 4``. They validate alike and mean the same
(docs/commands.md). Errors are exceptions: :class:`SceneError` for a scene file that cannot be
used (each problem with its file and line), ``ValueError`` for a bad option.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

__all__ = ["SceneError", "ServiceError", "Step", "Sequence", "Plan", "Prediction", "Choice", "Reply", "Client",
           "check_scene", "plan", "predict", "generate"]


class SceneError(Exception):
    """A scene file that cannot be used. ``problems`` lists (file, line, key, message), line 0
    where no line applies; ``str()`` is every problem, one per line."""

    def __init__(self, message: str, problems: List[Tuple[str, int, str, str]]):
        super().__init__(message)
        self.problems = problems


def _raise_scene_error(message: str, problems: list) -> None:  # called by _sdafarm
    raise SceneError(message, [tuple(p) for p in problems])


from . import _sdafarm  # noqa: E402  (after SceneError, which it raises)


def _flags(options: Dict[str, Any]) -> List[str]:
    """Keyword arguments as command-line flags: True is a switch, False and None leave it out."""
    flags = []
    for name, value in options.items():
        flag = "--" + name.replace("_", "-")
        if value is True:
            flags.append(flag)
        elif value is False or value is None:
            continue
        else:
            flags += [flag, str(value)]
    return flags


@dataclass
class Step:
    """One removal of a sequence: the object, the planner's cost of the step, how it ended."""

    object: str
    cost: Optional[float]  # None: infinite
    simulated: bool
    status: str = ""  # "" for the last object, taken with nothing left to disturb
    grasp: str = ""
    dropped: List[str] = field(default_factory=list)  # objects it made fall out of the workspace


@dataclass
class Sequence:
    order: List[str]
    cost: Optional[float]
    steps: List[Step]


@dataclass
class Plan:
    """A plan: the ranked sequences (best first), or, when no order avoids an infinite step,
    ``partial`` (the most that can be taken out) and ``left`` (each remaining object's status
    and message). ``report`` is the whole JSON report (docs/schemas/plan-report.schema.json)."""

    status: str  # optimal, gap_reached, time_limit, interrupted
    ranked: List[Sequence]
    partial: Optional[Sequence]
    left: List[Tuple[str, str, str]]  # (object, status, message)
    lower_bound: Optional[float]
    gap: Optional[float]
    exit_code: int  # as `sda plan`'s: 0 a plan, 1 none without an infinite step, 3 stopped early
    report: Dict[str, Any]

    @property
    def next_removal(self) -> Optional[str]:
        """The object to take out first, or None when nothing can be."""
        if self.ranked:
            return self.ranked[0].order[0]
        if self.partial and self.partial.order:
            return self.partial.order[0]
        return None


def _sequence(s: Dict[str, Any]) -> Sequence:
    steps = [Step(t["object"], t["cost"], t["simulated"], t.get("status", ""), t.get("grasp", ""),
                  [d["object"] for d in t.get("dropped", [])]) for t in s["steps"]]
    return Sequence(list(s["order"]), s["cost"], steps)


def check_scene(file: str) -> str:
    """Loads and checks a scene file as ``sda scene check`` does; returns its summary."""
    return _sdafarm.check_scene(str(file))


def plan(scene_file: str, policy: str = "sda", workers: int = 2, **options: Any) -> Plan:
    """Plans the scene as ``sda plan`` does, with ``workers`` simulator threads. ``options`` are
    sda plan's planner flags (engine, time_limit, gap, drops, event_cost, depth, samples,
    pose_noise, virtual_workers, …)."""
    text, exit_code = _sdafarm.plan(str(scene_file), policy, workers, _flags(options))
    report = json.loads(text)
    partial = report["partial"]
    termination = report["termination"]
    return Plan(
        status=termination["status"],
        ranked=[_sequence(s) for s in report["ranked"]],
        partial=_sequence(partial) if partial else None,
        left=[(x["object"], x["status"], x["message"]) for x in partial["left"]] if partial else [],
        lower_bound=termination["lower_bound"],
        gap=termination["gap"],
        exit_code=exit_code,
        report=report,
    )


@dataclass
class Prediction:
    """One removal simulated and judged, as ``sda predict --json`` says it."""

    status: str
    accepted: bool
    cost: Optional[float]  # under the scene's cost kind; None: infinite
    costs: Dict[str, float]
    message: str
    document: Dict[str, Any]
    events: int = 0  # passive objects it dropped, fell or tipped
    samples: List[Dict[str, Any]] = field(default_factory=list)  # each noisy copy's: status, value, events


def predict(scene_file: str, active: str, engine: str = "", samples: int = 1,
            pose_noise: Tuple[float, float] = (0.0, 0.0), seed: int = 0) -> Prediction:
    """Simulates removing ``active`` from the settled scene (``sda predict --active``); the
    engine is the scene's own unless given. With ``samples`` K > 1 and ``pose_noise`` (σ in
    metres, σ in degrees), also from K − 1 noisy copies of it, each settled first
    (``sda predict --samples``): ``Prediction.samples`` holds each copy's outcome and
    ``document["left_out"]`` the copies that did not come to rest."""
    noise = f"{float(pose_noise[0])!r},{float(pose_noise[1])!r}"
    doc = json.loads(_sdafarm.predict(str(scene_file), active, engine, int(samples), noise, int(seed)))
    return Prediction(doc["status"], doc["accepted"], doc["value"], doc.get("costs", {}), doc.get("message", ""), doc,
                      doc["events"], doc.get("samples", []))


def generate(output: str, kind: str = "container", objects: int = 6, seed: int = 0, engine: str = "mujoco") -> str:
    """Generates a messy pile (``sda scene generate``) and writes it to ``output``, only if what
    would be written loads (else :class:`SceneError`); returns its name."""
    name, _deepest = _sdafarm.generate(str(output), kind, objects, seed, engine)
    return name


class ServiceError(Exception):
    """The service refused a request: ``str()`` is its error, naming the field; ``reply`` is the
    whole reply (docs/schemas/service-reply.schema.json)."""

    def __init__(self, message: str, reply: Dict[str, Any]):
        super().__init__(message)
        self.reply = reply


@dataclass
class Choice:
    """A removal the service would make, in its order of preference."""

    object: str
    predicted: Optional[float]  # the predicted cost of removing it next; None: not simulated, or infinite
    grasp: Optional[str]  # the grasp candidate its simulation used


@dataclass
class Reply:
    """The service's answer: ``next_removal`` (None when nothing can be removed), the other
    ``choices`` should it fail, the whole ``order`` with each planned step's cost, and what
    the search proved. ``document`` is the reply as JSON (docs/schemas/service-reply.schema.json)."""

    status: str  # planned, nothing_removable
    next_removal: Optional[str]
    grasp: Optional[str]
    choices: List[Choice]
    order: List[Tuple[str, Optional[float]]]
    plan_status: Optional[str]  # sda's: optimal, gap_reached, time_limit, interrupted
    lower_bound: Optional[float]
    gap: Optional[float]
    left: List[Tuple[str, str, str]]  # (object, status, message) when no order takes everything out
    simulations: int
    reused: int  # outcomes of earlier requests of the same scene reused
    planning_time: float  # [s]
    document: Dict[str, Any]


Pose = Tuple[Tuple[float, float, float], Tuple[float, float, float, float]]  # position [m], quaternion w x y z


class Client:
    """A client of a running ``sda serve`` on the LCM bus at ``lcm_url`` (docs/service.md). The
    scene's files go with its first request, its hash after that. ``farm_key``: a key file
    (``sda farm keygen``) when the service has one."""

    def __init__(self, lcm_url: str, farm_id: str = "sda", farm_key: str = ""):
        self._connection = _sdafarm.ServiceConnection(lcm_url, farm_id, str(farm_key))

    def plan(self, scene_file: str, perceived: Optional[Dict[str, Pose]] = None, settle: bool = True,
             policy: str = "sda", time_limit: float = 0.0, gap: float = -1.0, engine: str = "",
             timeout: float = 60.0) -> Reply:
        """What to remove next from the scene as perceived: ``perceived`` maps each object still
        there to its pose (None: the scene file's poses). ``settle``: let the poses come to rest
        first. ``time_limit`` 0 and ``gap`` < 0 are the service's own; ``engine`` "" the scene's.
        Raises :class:`ServiceError` for a refused request, ``RuntimeError`` when no reply comes
        within ``timeout`` seconds beyond the time limit."""
        poses = [(name, tuple(p), tuple(q)) for name, (p, q) in (perceived or {}).items()]
        doc = json.loads(self._connection.ask(str(scene_file), poses, settle, policy, time_limit, gap, engine,
                                              timeout))
        if doc["status"] == "error":
            raise ServiceError(doc["error"], doc)
        choices = [Choice(c["object"], c["predicted"], c["grasp"]) for c in doc["choices"]]
        next_removal = doc["next_removal"]
        return Reply(
            status=doc["status"],
            next_removal=next_removal["object"] if next_removal else None,
            grasp=next_removal["grasp"] if next_removal else None,
            choices=choices,
            order=[(s["object"], s["cost"]) for s in doc["order"]],
            plan_status=doc["plan_status"],
            lower_bound=doc["lower_bound"],
            gap=doc["gap"],
            left=[(x["object"], x["status"], x["message"]) for x in doc["left"]],
            simulations=doc["simulations"],
            reused=doc["reused"],
            planning_time=doc["planning_time_s"],
            document=doc,
        )
