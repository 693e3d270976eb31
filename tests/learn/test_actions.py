"""The action inventor on the paper's App. D.1 example (picking up a cup), with its own relations."""
from lamp_pddl.learn.actions import ActionConfig, Transition, invent_actions, transitions

TYPES = {"table": "table", "cup1": "can", "cup2": "can", "gripper": "gripper", "base": "base"}
FAMILIES = {n: ("table_can_0", "table_can_1") for n in ("table_can_0", "table_can_1")}
FAMILIES |= {n: ("can_gripper_0", "can_gripper_1", "can_gripper_2") for n in ("can_gripper_0", "can_gripper_1",
                                                                               "can_gripper_2")}
FAMILIES |= {n: ("base_gripper_0", "base_gripper_1") for n in ("base_gripper_0", "base_gripper_1")}
NONE = {"table_can_0", "can_gripper_0", "base_gripper_0", "base_table_0"}
ROBOT = {"gripper", "base"}
STATIC = frozenset({"table"})


def _trace(cup: str, other: str):
    """S1..S4 of the paper's Fig. 6/7 with the other cup standing on the table throughout."""
    ctx = {("table_can_1", ("table", other)), ("can_gripper_0", (other, "gripper"))}
    s1 = {("table_can_1", ("table", cup)), ("can_gripper_1", (cup, "gripper")), ("base_gripper_0", ("base", "gripper")),
          ("base_table_1", ("base", "table"))}
    s2 = s1 - {("can_gripper_1", (cup, "gripper"))} | {("can_gripper_2", (cup, "gripper"))}
    s3 = s2 - {("table_can_1", ("table", cup))} | {("table_can_0", ("table", cup))}
    s4 = s3 - {("base_gripper_0", ("base", "gripper"))} | {("base_gripper_1", ("base", "gripper"))}
    return [frozenset(s | ctx) for s in (s1, s2, s3, s4)]


def _learn():
    traces = [(0, [0, 1, 2, 3], _trace("cup1", "cup2")), (1, [0, 1, 2, 3], _trace("cup2", "cup1"))]
    return invent_actions(transitions(traces), TYPES, NONE, ROBOT, FAMILIES, ActionConfig(min_support=2), STATIC)


def _by_add(actions):
    return {a.add_effects: a for a in actions}


def test_three_clusters_with_the_papers_effects():
    acts = _by_add(_learn())
    assert set(acts) == {(("can_gripper_2", ("can_p1", "gripper_p1")),), (("table_can_0", ("table_p1", "can_p1")),),
                         (("base_gripper_1", ("base_p1", "gripper_p1")),)}
    grasp = acts[(("can_gripper_2", ("can_p1", "gripper_p1")),)]
    # the paper's delete effect plus the pair's other (mutually exclusive) relation
    assert set(grasp.delete_effects) == {("can_gripper_1", ("can_p1", "gripper_p1")),
                                         ("can_gripper_0", ("can_p1", "gripper_p1"))}
    assert all(a.support == 2 for a in acts.values())


def _names(atoms):
    """Atoms with variable names reduced to their type (the paper writes ?table, ?can ...)."""
    return {(p, tuple(v.split("_")[0] for v in args)) for p, args in atoms}


def test_preconditions_are_intersected_and_pruned_as_in_the_paper():
    acts = _by_add(_learn())
    c12 = acts[(("can_gripper_2", ("can_p1", "gripper_p1")),)]
    c23 = acts[(("table_can_0", ("table_p1", "can_p1")),)]
    c34 = acts[(("base_gripper_1", ("base_p1", "gripper_p1")),)]
    assert _names(c12.preconditions) == {("table_can_1", ("table", "can")), ("can_gripper_1", ("can", "gripper")),
                                         ("base_gripper_0", ("base", "gripper"))}  # base_table_1 pruned
    assert _names(c23.preconditions) == {("table_can_1", ("table", "can")), ("can_gripper_2", ("can", "gripper")),
                                         ("base_gripper_0", ("base", "gripper")), ("base_table_1", ("base", "table"))}
    assert _names(c34.preconditions) == {("table_can_0", ("table", "can")), ("can_gripper_2", ("can", "gripper")),
                                         ("base_gripper_0", ("base", "gripper")), ("base_table_1", ("base", "table"))}


def test_parameters_are_the_four_objects_and_context_never_leaks_in():
    for a in _learn():
        assert sorted(t for _, t in a.parameters) == ["base", "can", "gripper", "table"]
        # the other cup (related only by a _0 relation) never becomes a parameter
        assert len([t for _, t in a.parameters if t == "can"]) == 1


def test_lifting_is_independent_of_which_cup_was_picked():
    a = _learn()
    b = invent_actions(transitions([(5, [0, 1, 2, 3], _trace("cup2", "cup1")),
                                    (3, [0, 1, 2, 3], _trace("cup1", "cup2"))]), TYPES, NONE, ROBOT, FAMILIES,
                       ActionConfig(min_support=2), STATIC)
    assert a == b


def test_one_off_transitions_are_not_actions():
    odd = [Transition(0, 1, frozenset({("table_can_1", ("table", "cup1"))}),
                      frozenset({("table_can_0", ("table", "cup1"))}))]
    assert invent_actions(odd, TYPES, NONE, ROBOT, FAMILIES, ActionConfig(min_support=2), STATIC) == []


def _learn_with_a_missed_classification(fraction: float):
    """Five demos of the pick; in one the classifier missed "base at the table" before the lift."""
    traces = []
    for d in range(5):
        cup, other = ("cup1", "cup2") if d % 2 == 0 else ("cup2", "cup1")
        states = _trace(cup, other)
        if d == 4:
            states = [s - {("base_table_1", ("base", "table"))} | {("base_table_0", ("base", "table"))}
                      for s in states]
        traces.append((d, [0, 1, 2, 3], states))
    return _by_add(invent_actions(transitions(traces), TYPES, NONE, ROBOT, FAMILIES,
                                  ActionConfig(min_support=2, precondition_fraction=fraction), STATIC))


def test_soft_intersection_keeps_a_precondition_that_one_demo_missed():
    lift = (("table_can_0", ("table_p1", "can_p1")),)
    strict = _learn_with_a_missed_classification(1.0)[lift]
    soft = _learn_with_a_missed_classification(0.8)[lift]
    assert ("base_table_1", ("base", "table")) not in _names(strict.preconditions)
    assert ("base_table_1", ("base", "table")) in _names(soft.preconditions)
    assert ("base_table_0", ("base", "table")) not in _names(soft.preconditions)  # 1 of 5 is below 0.8


def _lift_trace(cup: str, grasp: str):
    """The cup, held in ``grasp``, leaves the table."""
    held = {("gripper_can_" + grasp, ("gripper", cup)), ("holding_gripper_can", ("gripper", cup))}
    return [frozenset(held | {("table_can_1", ("table", cup))}), frozenset(held | {("table_can_0", ("table", cup))})]


def test_transitions_from_different_grasps_are_different_actions():
    traces = [(i, [0, 1], _lift_trace(cup, g)) for i, (cup, g) in enumerate(
        [("cup1", "2"), ("cup2", "2"), ("cup1", "3"), ("cup2", "3")])]
    families = FAMILIES | {n: ("table_can_0", "table_can_1") for n in ("table_can_0", "table_can_1")}
    grasps = frozenset({"gripper_can_2", "gripper_can_3"})
    split = invent_actions(transitions(traces), TYPES, NONE, ROBOT, families, ActionConfig(min_support=2), STATIC,
                           grasps)
    assert len(split) == 2 and all(a.support == 2 for a in split)
    assert sorted(_names(a.preconditions) & {("gripper_can_2", ("gripper", "can")), ("gripper_can_3", ("gripper", "can"))}
                  for a in split) == [{("gripper_can_2", ("gripper", "can"))}, {("gripper_can_3", ("gripper", "can"))}]
    # the paper's clustering (effects only): one action whose intersection names no grasp
    merged = invent_actions(transitions(traces), TYPES, NONE, ROBOT, families,
                            ActionConfig(min_support=2, split_by_grasp=False), STATIC, grasps)
    assert len(merged) == 1 and merged[0].support == 4
    assert not any(p.startswith("gripper_can_") for p, _ in merged[0].preconditions)
    assert ("holding_gripper_can", ("gripper_extra_p1", "can_p1")) in merged[0].preconditions


def test_a_symmetric_effect_numbers_the_held_object_the_same_in_every_transition():
    # "stand a leg beside the other": the effect is symmetric in the two planks, so both
    # numberings give the same lifted effect. Which plank is held must decide the numbering,
    # or "holding" is p1 in one demo and p2 in the other and the intersection drops it (an
    # action no robot carries out)
    types = {"gripper": "gripper", "loc": "loc", "plank1": "plank", "plank2": "plank", "plank3": "plank"}
    fam = {f"plank_plank_{k}": ("plank_plank_0", "plank_plank_1") for k in (0, 1)}

    def trace(held: str, rest: str):
        before = {("holding_gripper_plank", ("gripper", held)), ("gripper_plank_0", ("gripper", held)),
                  ("gripper_plank_0", ("gripper", rest)), ("plank_plank_0", (held, rest)),
                  ("plank_plank_0", (rest, held)), ("loc_plank_1", ("loc", rest))}
        after = before - {("plank_plank_0", (held, rest)), ("plank_plank_0", (rest, held))} \
            | {("plank_plank_1", (held, rest)), ("plank_plank_1", (rest, held))}
        return [frozenset(before), frozenset(after)]

    # the held plank sorts first by name in one demo and last in the others
    traces = [(0, [0, 1], trace("plank1", "plank2")), (1, [0, 1], trace("plank3", "plank1")),
              (2, [0, 1], trace("plank2", "plank1"))]
    acts = invent_actions(transitions(traces), types, {"plank_plank_0", "gripper_plank_0", "loc_plank_0"},
                          {"gripper"}, fam, ActionConfig(min_support=2, precondition_fraction=1.0))
    assert len(acts) == 1 and acts[0].support == 3
    pre = set(acts[0].preconditions)
    held = [args[1] for p, args in pre if p == "holding_gripper_plank"]
    assert len(held) == 1  # kept by the intersection: every demo held the same variable
    rest = ({"plank_p1", "plank_p2"} - set(held)).pop()
    assert ("loc_plank_1", ("loc_extra_p1", rest)) in pre


def test_placing_a_cup_on_a_table_takes_it_off_every_other_table_and_counter():
    """A put-down names one table; the vocabulary's exclusions add that the cup is then in no
    region of any other table or the counter, which no one-table demo shows."""
    down = [(i, [0, 1], list(reversed(_lift_trace(cup, "2")))) for i, cup in enumerate(("cup1", "cup2"))]
    exclusions = {"table_can_1": (1, (("counter_can_1", "counter_can_0", 1), ("table_can_1", "table_can_0", 1)))}
    put, = invent_actions(transitions(down), TYPES, NONE, ROBOT, FAMILIES, ActionConfig(min_support=2), STATIC,
                          exclusions=exclusions)
    assert put.add_effects == (("table_can_1", ("table_p1", "can_p1")),)
    assert put.resets == (("counter_can_1", "counter_can_0", "can_p1", 1, ()),
                          ("table_can_1", "table_can_0", "can_p1", 1, ()))
    plain, = invent_actions(transitions(down), TYPES, NONE, ROBOT, FAMILIES,
                            ActionConfig(min_support=2, exclusions=False), STATIC, exclusions=exclusions)
    assert plain.resets == ()



def _drive_trace(arm: str, extra: bool):
    """The base drives to the table with the arm in ``arm`` relative to it (tucked, or carrying);
    ``extra``: a cup stands in front of the base as it leaves (a coincidence of where it came from)."""
    pose = {("base_gripper_" + arm, ("base", "gripper"))}
    front = {("base_can_1", ("base", "cup1"))} if extra else set()
    return [frozenset(pose | front | {("base_table_0", ("base", "table"))}),
            frozenset(pose | front | {("base_table_1", ("base", "table"))})]


def test_a_drive_becomes_one_action_per_arm_pose_with_the_whole_clusters_preconditions():
    # the Dinner demonstrator drives tucked with an empty hand and in a carrying pose otherwise;
    # one "drive" action whose intersection names no pose let plans drive with the arm out
    families = FAMILIES | {n: ("base_gripper_0", "base_gripper_1", "base_gripper_2")
                           for n in ("base_gripper_0", "base_gripper_1", "base_gripper_2")}
    families |= {n: ("base_table_0", "base_table_1") for n in ("base_table_0", "base_table_1")}
    families |= {n: ("base_can_0", "base_can_1") for n in ("base_can_0", "base_can_1")}
    runs = [("1", True), ("1", True), ("1", True), ("2", False), ("2", False), ("2", False), ("0", False)]
    traces = [(i, [0, 1], _drive_trace(arm, extra)) for i, (arm, extra) in enumerate(runs)]
    split = invent_actions(transitions(traces), TYPES, NONE, ROBOT, families, ActionConfig(min_support=2), STATIC)
    poses = {p for a in split for p, _ in a.preconditions if p.startswith("base_gripper_")}
    assert len(split) == 2 and poses == {"base_gripper_1", "base_gripper_2"}  # the one-off pose is no action
    assert sorted(a.support for a in split) == [3, 3]
    for a in split:  # one pose each, and the cup in front (3 of 7) is no precondition of either
        assert len([p for p, _ in a.preconditions if p.startswith("base_gripper_")]) == 1
        assert not any(p.startswith("base_can_") for p, _ in a.preconditions)
        assert a.add_effects == (("base_table_1", ("base_p1", "table_p1")),)
    merged = invent_actions(transitions(traces), TYPES, NONE, ROBOT, families,
                            ActionConfig(min_support=2, split_by_robot_pose=False), STATIC)
    assert len(merged) == 1 and not any(p.startswith("base_gripper_") for p, _ in merged[0].preconditions)


def test_an_arm_move_is_not_split_by_the_arms_own_pose():
    # only a part moving relative to the scenery splits: the gripper leaving the table with the
    # base standing still keeps no pose relative to a moving part
    families = FAMILIES | {n: ("gripper_table_0", "gripper_table_1") for n in ("gripper_table_0", "gripper_table_1")}
    traces = []
    for i, arm in enumerate(["1", "1", "0", "0"]):
        pose = frozenset({("base_gripper_" + arm, ("base", "gripper"))})
        traces.append((i, [0, 1], [pose | {("gripper_table_1", ("gripper", "table"))},
                                   pose | {("gripper_table_0", ("gripper", "table"))}]))
    acts = invent_actions(transitions(traces), TYPES, NONE, ROBOT, families, ActionConfig(min_support=2), STATIC)
    assert len(acts) == 1 and acts[0].support == 4
