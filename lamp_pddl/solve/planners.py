"""Task-plan generators: a typed PDDL problem in, a stream of plans out (best first).

Every generator implements :class:`PlanGenerator`: ``plans(domain, problem, k, timeout)`` yields
up to ``k`` distinct plans as lists of :class:`~lamp_pddl.pddl.structs.GroundOperator`. They are
registered by name in :data:`PLANNERS` (lazy imports, plus the ``lamp_pddl.planners`` entry-point
group), so a user's own planner plugs in without touching lamp_pddl.

* ``agenda``: a first plan built a few goal objects at a time (:mod:`lamp_pddl.solve.agenda`),
  then ``oneshot``'s plans.
* ``kstar``: K* top-k planning (``kstar-planner``, built on Fast Downward), run as a child
  process in its own session with a hard timeout that kills the whole process group.
* ``oneshot``: any unified-planning oneshot engine (Fast Downward by default, with
  ``fast_downward_search_time_limit`` as well as UP's timeout); one plan per call, then a
  forbid-iterative loop: each found plan is excluded by an extra goal-reachability condition.
* ``symk``: SymK top-k planning (``up-symk``, symbolic search on Fast Downward), through
  unified-planning's anytime interface: plans stream out as SymK finds them, cheapest first.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Iterator, Protocol, runtime_checkable

from lamp_pddl.errors import LampError
from lamp_pddl.registry import Registry


class PlannerTimeout(LampError):
    """The task planner ran out of time before finding (more) plans."""


@runtime_checkable
class PlanGenerator(Protocol):
    name: str

    def plans(self, domain, problem, k: int, timeout: float) -> Iterator[list]:
        """Up to ``k`` distinct plans, best first; stops silently when there are no more."""


def first_plan(planner: "PlanGenerator", domain, problem, timeout: float) -> tuple[list | None, str | None]:
    """``(plan, None)``: ``planner``'s first plan within ``timeout``; ``(None, None)``: there is
    none; ``(None, why)``: none came in time. The plan stream is closed after it, so a planner
    process it holds (a K* or forbid-iterative loop) ends here, not when it is collected."""
    plans = planner.plans(domain, problem, 1, timeout)
    try:
        return next(iter(plans), None), None
    except PlannerTimeout as exc:
        return None, str(exc)
    finally:
        close = getattr(plans, "close", None)
        if close is not None:
            close()


def _write(domain, problem, folder: Path) -> tuple[Path, Path]:
    from lamp_pddl.pddl.up_bridge import write_domain_pddl, write_problem_pddl

    return write_domain_pddl(domain, folder / "domain.pddl"), write_problem_pddl(domain, problem,
                                                                                 folder / "problem.pddl")


def parse_plan_lines(lines: list[str], domain, problem) -> list:
    """``["(a1 g c1 t)", "a2 g c1 t"...]`` -> ground operators of ``domain``."""
    objs = {o.name: o for o in problem.all_objects}
    out = []
    for line in lines:
        words = line.strip().strip("()").split()
        if not words:
            continue
        op = domain.operator_named(words[0].lower())
        out.append(op.ground([objs[w.lower()] for w in words[1:]], domain.types))
    return out


def kill_group(proc: subprocess.Popen) -> None:
    """SIGKILL the process group that ``proc`` leads (it was started in its own session) and reap it.

    A planner runs in its own session so that a timeout can end the driver, the translator and
    the search together; the same isolation keeps a terminal's Ctrl-C from reaching them, so an
    interrupted caller must end them itself or they run on until their own time limit.
    """
    _sigkill_group(proc)
    proc.wait()


def _sigkill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:  # the group has ended already
        pass


def run_killable(cmd: list[str], timeout: float, cwd: str | None = None) -> tuple[int | None, str, str]:
    """Run ``cmd`` (an argument list) in its own session; on timeout, or if this call is
    interrupted (KeyboardInterrupt, the CLI's SIGTERM), kill its whole process group."""
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=cwd, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
        return proc.returncode, out.decode(errors="replace"), err.decode(errors="replace")
    except subprocess.TimeoutExpired:
        _sigkill_group(proc)
        out, err = proc.communicate()
        return None, out.decode(errors="replace"), err.decode(errors="replace")
    except BaseException:
        kill_group(proc)
        raise


class KStarPlanner:
    """Top-k plans from K* (``kstar-planner``), heuristic configurable (default lmcut)."""

    name = "kstar"

    def __init__(self, heuristic: str = "lmcut(transform=undo_to_origin())"):
        self.heuristic = heuristic

    def plans(self, domain, problem, k: int, timeout: float) -> Iterator[list]:
        import kstar_planner
        from kstar_planner.planners import default_build_args

        with tempfile.TemporaryDirectory(prefix="lamp_kstar_") as tmp:
            d, p = _write(domain, problem, Path(tmp))
            result = Path(tmp) / "plans.json"
            limit = max(1, int(timeout))
            cmd = [sys.executable, "-B", "-m", "kstar_planner.driver.main", *default_build_args,
                   "--overall-time-limit", f"{limit}s", str(d), str(p),
                   "--search", f"kstar({self.heuristic}, k={k}, max_time={limit}, find_unordered_plans=false, "
                               f"dump_plan_files=false, json_file_to_dump={result})"]
            del kstar_planner
            code, out, err = run_killable(cmd, timeout + 5, cwd=tmp)
            if code is None and not result.is_file():
                raise PlannerTimeout(f"K* found no plan within {timeout:.0f} s")
            if not result.is_file() or result.stat().st_size == 0:
                return
            plans = json.loads(result.read_text())["plans"]
        for plan in plans:
            yield parse_plan_lines(plan["actions"], domain, problem)


def _private_sas_fast_downward():
    """UP's Fast Downward engine with the translator output in UP's own temporary directory.

    The Fast Downward driver writes ``output.sas`` into the working directory; two solves in
    one directory (an evaluation's parallel jobs, or a user's two terminals) then read each
    other's tasks and return plans of actions the problem does not have. ``--sas-file`` next to
    the plan file (UP's per-call temporary directory) keeps every call to itself.
    """
    import os

    from up_fast_downward import FastDownwardPDDLPlanner

    class PrivateSasFastDownward(FastDownwardPDDLPlanner):
        def _base_cmd(self, plan_filename: str):
            cmd = super()._base_cmd(plan_filename)
            return cmd[:2] + ["--sas-file", os.path.join(os.path.dirname(plan_filename), "output.sas")] + cmd[2:]

    return PrivateSasFastDownward


_LAMA_HEURISTICS = ("let(hlm,eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()),"
                    "pref=false),cost_type=one),let(hff,eval_modify_costs(ff(),cost_type=one),{}))")
FAST_DOWNWARD_SEARCHES = {
    "lama-first": None,  # the driver's alias (up-fast-downward's default)
    "lama-first-typed": _LAMA_HEURISTICS.format(
        "lazy(alt([single(hff),single(hff,pref_only=true),single(hlm),single(hlm,pref_only=true),"
        "type_based([hff,g()])],boost=1000),preferred=[hff,hlm],cost_type=one,reopen_closed=false)"),
}
"""Fast Downward searches :class:`OneshotPlanner` runs, by name.

``lama-first-typed`` is LAMA's first iteration (lazy greedy search on FF and landmarks with
preferred operators) with one more open list that alternates with LAMA's: type-based
exploration (Xie, Mueller and Holte, AAAI 2014) over buckets of (FF value, depth), which expands
states from every bucket in turn and so leaves a plateau that greedy search sits on. Learned
models have long plans over many small actions; on the learned Cafe model for 16 cans the FF
value stays at 71 of 72 for 120 s in plain greedy search, and ``lama-first`` took 64 s for the
model without resets and more than 120 s with them, against 14 s and 17 s for
``lama-first-typed``. Where ``lama-first`` is quick both expand about as many states (see
``benchmarks/bench_topk.py --fd-searches``)."""


class OneshotPlanner:
    """Any unified-planning oneshot engine; further plans by forbidding the ones found.

    ``forbid="supersequences"`` (default) forbids every plan holding a found plan's reduced steps
    in their order (:func:`~lamp_pddl.solve.forbid.forbid_supersequences`), so each new plan
    differs in a step the goal needs or in their order; ``"plans"`` forbids the found plans
    exactly (the next is often the last one plus a useless loop). ``search`` names the Fast
    Downward search (:data:`FAST_DOWNWARD_SEARCHES`); other engines ignore it."""

    name = "oneshot"
    runs_an_engine = True
    """It takes a unified-planning engine name and a Fast Downward search (``--planner``,
    ``--fd-search``); :func:`~lamp_pddl.solve.run.make_planner` passes them to any planner class
    that says so, a plugged-in one too."""

    def __init__(self, engine: str = "fast-downward", forbid: str = "supersequences",
                 search: str = "lama-first-typed"):
        if forbid not in ("supersequences", "plans"):
            raise ValueError(f"forbid must be 'supersequences' or 'plans', not {forbid!r}")
        if search not in FAST_DOWNWARD_SEARCHES:
            raise ValueError(f"search must be one of {', '.join(sorted(FAST_DOWNWARD_SEARCHES))}, not {search!r}")
        self.engine = engine
        self.forbid = forbid
        self.search = search

    def _solve(self, up_problem, timeout: float):
        from unified_planning.engines import PlanGenerationResultStatus as S
        from unified_planning.shortcuts import OneshotPlanner as UPOneshot

        if self.engine == "fast-downward":
            search = FAST_DOWNWARD_SEARCHES[self.search]
            engine = _private_sas_fast_downward()(
                fast_downward_search_time_limit=f"{max(1, int(timeout))}s",
                fast_downward_translate_options=["--invariant-generation-max-candidates", "0"],
                **({"fast_downward_search_config": search} if search else {}))
        else:
            engine = UPOneshot(name=self.engine)
        freeze = getattr(up_problem, "freeze_kind", None)
        if freeze is not None:
            freeze()  # finished: forbid.py adds to it only before this
        with engine as planner:
            try:
                res = planner.solve(up_problem, timeout=timeout)
            except BaseException:
                # UP kills its child (own session) on timeout only; interrupted, it would leave
                # the Fast Downward driver and search running
                proc = getattr(planner, "_process", None)
                if isinstance(proc, subprocess.Popen) and proc.poll() is None:
                    kill_group(proc)
                raise
        if res.status in (S.SOLVED_SATISFICING, S.SOLVED_OPTIMALLY):
            return res.plan
        if res.status == S.TIMEOUT:
            raise PlannerTimeout(f"{self.engine} found no plan within {timeout:.0f} s")
        return None

    def plans(self, domain, problem, k: int, timeout: float) -> Iterator[list]:
        from lamp_pddl.pddl.up_bridge import plan_from_up, to_up
        from lamp_pddl.solve.forbid import forbid_plans, forbid_supersequences
        from lamp_pddl.solve.reduce import reduce_plan

        deadline = time.monotonic() + timeout
        found: list[list] = []
        reduced: list[list] = []
        while len(found) < k:
            left = deadline - time.monotonic()
            if left <= 0.5:
                if not found:
                    raise PlannerTimeout(f"{self.engine} found no plan within {timeout:.0f} s")
                return
            if not found:
                up_problem = to_up(domain, problem)
            elif self.forbid == "supersequences":
                up_problem = forbid_supersequences(domain, problem, reduced)
            else:
                up_problem = forbid_plans(domain, problem, found)
            try:
                plan = self._solve(up_problem, left)
            except PlannerTimeout:
                if not found:
                    raise
                return  # out of time for further plans: the ones found stand
            if plan is None:
                return
            ops = plan_from_up(plan, domain, problem) if not found else _strip(plan, domain, problem)
            if ops in found:
                return
            found.append(ops)
            reduced.append(reduce_plan(ops, problem.init, problem.goal))
            yield ops


def _strip(plan, domain, problem) -> list:
    """Map a plan of the forbidding compilation back to the original operators (by name)."""
    lines = [f"({a.action.name} {' '.join(str(p) for p in a.actual_parameters)})" for a in plan.actions]
    return parse_plan_lines(lines, domain, problem)


class SymKPlanner:
    """Top-k plans from SymK (``up-symk``), streamed through unified-planning's AnytimePlanner.

    SymK's top-k search (``symk_bd``, ``symk_fw``) enumerates plans in order of cost, so the first
    plan is optimal (for our unit-cost domains: shortest) and, unlike K*, each plan is handed over
    as soon as it is found, so the solver can start refining it while SymK keeps searching. SymK
    reports the last plan twice (once found, once as the final result), hence the de-duplication.

    Why these options: the Fast Downward driver writes its translator output ``output.sas`` into
    the *current* directory, and a killed run leaves it there (and two runs in one directory would
    share it), so ``--sas-file`` puts it in a temporary directory of ours. UP's timeout ends the
    run by SIGTERM to the child's whole process group; the driver's ``--overall-time-limit`` (CPU
    rlimits, SIGKILL at the hard limit) is a backstop a few seconds later, should that fail or
    this process die first. ``loopless`` asks for plans that never revisit a state.

    ``direction``: forward search (``fw``, our default) returns the same plans every time; SymK's
    own default, bidirectional search (``bd``), picks its next step by measured time, so which
    plans of equal cost it returns (and their order) varies from run to run on the same input,
    and lamp_pddl promises the same result for the same data and seed.
    """

    name = "symk"

    def __init__(self, direction: str = "fw", loopless: bool = False):
        if direction not in ("bd", "fw", "bw"):
            raise ValueError(f"SymK search direction must be 'bd', 'fw' or 'bw', not {direction!r}")
        self.direction = direction
        self.loopless = loopless

    def plans(self, domain, problem, k: int, timeout: float) -> Iterator[list]:
        from unified_planning.engines import PlanGenerationResultStatus as S
        from unified_planning.shortcuts import AnytimePlanner

        from lamp_pddl.pddl.up_bridge import plan_from_up, to_up

        up_problem = to_up(domain, problem)
        deadline = time.monotonic() + timeout
        seen: set[tuple] = set()
        out_of_time = False
        with tempfile.TemporaryDirectory(prefix="lamp_symk_") as tmp:
            search = (f"symk_{self.direction}(simple={self.loopless},plan_selection=top_k(num_plans={k},"
                      f"dump_plans=true),bound=infinity)")
            params = {"number_of_plans": k, "symk_anytime_search_config": search,
                      "symk_driver_options": ["--sas-file", str(Path(tmp) / "output.sas"),
                                              "--overall-time-limit", f"{int(timeout) + 5}s"]}
            with AnytimePlanner(name="symk", params=params) as planner:
                for res in planner.get_solutions(up_problem, timeout=timeout):
                    if res.plan is not None and len(seen) < k:
                        ops = plan_from_up(res.plan, domain, problem)
                        if tuple(ops) not in seen:
                            seen.add(tuple(ops))
                            yield ops
                    if res.status == S.TIMEOUT or (res.status == S.INTERNAL_ERROR and time.monotonic() >= deadline):
                        out_of_time = True
        if out_of_time and not seen:
            raise PlannerTimeout(f"SymK found no plan within {timeout:.0f} s")


PLANNERS = Registry("lamp_pddl.planners", {
    "agenda": "lamp_pddl.solve.agenda:GoalAgendaPlanner",
    "kstar": "lamp_pddl.solve.planners:KStarPlanner",
    "oneshot": "lamp_pddl.solve.planners:OneshotPlanner",
    "symk": "lamp_pddl.solve.planners:SymKPlanner",
}, "plan generator")
