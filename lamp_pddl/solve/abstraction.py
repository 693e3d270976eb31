"""A task seen through a learned model: its objects, abstract states and the planning problem.

The learner knows bodies only by name, type and geometry; a test task has other bodies (more
cans, a different robot). :class:`TaskView` builds the learner objects of the task's scene and
robot, evaluates the model's classifiers on any world state, and turns the task into a typed
PDDL :class:`~lamp_pddl.pddl.structs.Problem` with the goal atoms of :mod:`lamp_pddl.solve.goals`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.learn.model import LearnedModel
from lamp_pddl.learn.objects import LearnerObject, learner_objects
from lamp_pddl.learn.relations import Atom, Vocabulary
from lamp_pddl.scene import Scene, WorldState


@dataclass
class TaskView:
    model: LearnedModel
    scene: Scene
    objects: tuple[LearnerObject, ...]
    grippers: tuple[str, ...]
    vocabulary: Vocabulary

    @staticmethod
    def create(model: LearnedModel, scene: Scene, link_frames: tuple[str, ...], grippers: tuple[str, ...]
               ) -> "TaskView":
        objects = learner_objects(scene, tuple(f for f in link_frames if f in model.types), "task scene")
        vocabulary = model.vocabulary(objects, grippers)
        vocabulary.remember_rows()  # a solve classifies thousands of states of this one scene
        return TaskView(model, scene, objects, grippers, vocabulary)

    def index(self, name: str) -> int:
        return self.vocabulary.index[name]

    def poses(self, state: WorldState, links: dict[str, Pose]) -> tuple[np.ndarray, np.ndarray]:
        """``(n, 7)`` poses and ``(n,)`` held indices of the learner objects in ``state``."""
        out = np.empty((len(self.objects), 7))
        held = np.full(len(self.objects), -1, dtype=np.int64)
        for j, o in enumerate(self.objects):
            if o.name in links:
                out[j] = links[o.name].to_array()
            elif o.name in state.poses:
                out[j] = state.poses[o.name].to_array()
            else:
                out[j] = self.scene.fixed_pose(o.name).to_array()
        for g, obj in state.held.items():
            if obj is not None and g in self.vocabulary.index:
                held[self.index(g)] = self.index(obj)
        return out, held

    def abstract(self, state: WorldState, links: dict[str, Pose]) -> frozenset[Atom]:
        poses, held = self.poses(state, links)
        return self.vocabulary.state(poses, held) | self.vacuous_free()

    def abstract_many(self, states: list[tuple[WorldState, dict[str, Pose]]]) -> list[frozenset[Atom]]:
        """:meth:`abstract` of many states in one pass of the classifiers (they are vectorised
        over steps): a refiner checking a thousand candidate placements pays one call, not a
        thousand."""
        if not states:
            return []
        arrays = [self.poses(s, links) for s, links in states]
        code = self.vocabulary.codes(np.stack([a[0] for a in arrays]), np.stack([a[1] for a in arrays]))
        extra = self.vacuous_free()
        return [self.vocabulary.decode(row) | extra for row in code]

    def vacuous_free(self) -> frozenset[Atom]:
        """``free_t1_t2_k(x)`` for type pairs the scene has no ``t2`` of: region k of x has room
        for another ``t2``, since none is there. (A dinner task with bowls only must still meet a
        learned precondition "the base has room for a glass", true in every demonstration.)"""
        from lamp_pddl.learn.relations import free_name

        present = {pv.table.types for pv in self.vocabulary.pairs}
        by_type: dict[str, list[str]] = {}
        for o in self.objects:
            by_type.setdefault(o.type, []).append(o.name)
        return frozenset((free_name(t, k), (x,)) for t in self.model.free_pairs if t not in present
                         and t[1] not in by_type for x in by_type.get(t[0], ())
                         for k in range(1, len(self.model.regions[t]) + 1))

    # ------------------------------------------------------------------ PDDL
    def pddl_names(self) -> dict[str, str]:
        """Body name -> PDDL object name. A robot part is named after its type (``gripper``), and
        PDDL keeps one namespace for types and objects, so such parts become ``gripper1``."""
        types = set(self.model.types)
        names = {o.name: (f"{o.name}1" if o.name in types else o.name) for o in self.objects}
        if len(set(names.values())) != len(names):
            raise ValueError(f"PDDL object names clash: {sorted(names.values())}")
        return names

    def body_of(self, pddl_name: str) -> str:
        return {v: k for k, v in self.pddl_names().items()}[pddl_name]

    def problem(self, name: str, init: frozenset[Atom], goal: frozenset[Atom]):
        from lamp_pddl.pddl.structs import Object, Problem

        domain = self.model.to_domain()
        types = domain.type_by_name
        names = self.pddl_names()
        objs = {o.name: Object(names[o.name], types[o.type]) for o in self.objects if o.type in types}
        preds = {p.name: p for p in domain.predicates}

        def ground(atoms):
            return frozenset(preds[p](*(objs[a] for a in args)) for p, args in atoms if p in preds)

        return domain, Problem(name, domain, tuple(objs.values()), ground(init), ground(goal))
