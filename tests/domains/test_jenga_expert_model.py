"""The Jenga expert model's flat structures (domains/jenga/expert_model.py): its written files,
the slots' support and hand-room rules, and a tower built with it."""
import json

from lamp_pddl.cli.main import main
from lamp_pddl.domains import get_domain
from lamp_pddl.expert import expert_dir


def test_jenga_expert_files_are_what_its_generator_writes():
    from lamp_pddl.domains.jenga import expert_model

    d = expert_dir("jenga")
    assert (d / "expert.yaml").read_text() == expert_model.expert_yaml()
    assert (d / "domain.pddl").read_text() == expert_model.expert_pddl()


def test_jenga_expert_lays_no_block_under_another_so_every_block_is_laid_on_blocks_already_there():
    from lamp_pddl.domains.jenga import expert_model as em
    from lamp_pddl.domains.jenga.structures import BH

    slots, above = em.model_slots()
    assert len(set(slots)) == len(slots) and slots == sorted(slots)
    tower = em.structure_slots("jenga_tower_6")
    assert set(tower[3:]) <= set(above[tower[0]]) and set(tower[3:]) <= set(above[tower[1]])  # crosswise layer
    pyramid = em.structure_slots("pyramid_6")
    assert pyramid[3] in above[pyramid[0]] and pyramid[3] in above[pyramid[1]] and pyramid[3] not in above[pyramid[2]]
    for name in em.FLAT:  # every block above the table lies on a block of its own structure
        own = em.structure_slots(name)
        assert all(any(s in above[t] for t in own) for s in own if s.z > BH / 2), name
    pddl = (expert_dir("jenga") / "domain.pddl").read_text()
    k = slots.index(tower[0]) + 1
    laying = pddl[pddl.index(f"(:action place_at_slot_{k}\n"):]
    laying = laying[:laying.index(":effect")]
    assert all(f"(free_loc_block_{slots.index(t) + 1} ?m)" in laying for t in tower[3:])


def test_jenga_expert_lays_no_block_beside_a_higher_one_in_the_hands_way():
    from lamp_pddl.domains.jenga import expert_model as em

    slots, above = em.model_slots()
    room = em.hand_room(slots)
    pyramid = em.structure_slots("pyramid_6")  # bottom row 0-2, second row 3-4 (3 on 0 and 1), top 5
    assert pyramid[4] in room[pyramid[0]] and pyramid[3] in room[pyramid[2]]  # 3.2 cm beside, one layer up
    assert pyramid[4] not in above[pyramid[0]] and pyramid[3] not in above[pyramid[2]]  # and on neither
    assert not set(room[pyramid[5]]) & set(pyramid) and not any(t.z <= s.z for s in slots for t in room[s])  # only higher
    pddl = (expert_dir("jenga") / "domain.pddl").read_text()
    k = slots.index(pyramid[0]) + 1
    laying = pddl[pddl.index(f"(:action place_at_slot_{k}\n"):]
    laying = laying[:laying.index(":effect")]
    assert f"(free_loc_block_{slots.index(pyramid[4]) + 1} ?m)" in laying


def test_jenga_expert_builds_a_two_layer_tower_and_the_trajectory_validates(tmp_path):
    task_file = get_domain("jenga").test_task("jenga_tower_6").save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:jenga", str(task_file), "-o", str(out), "--timeout", "180", "--quiet"]) == 0
    result = json.loads((out / "result.json").read_text())
    assert result["status"] == "solved" and result["n_objects"] == 6
    steps = (out / "plan.txt").read_text().splitlines()
    assert sum(s.startswith("(place_at_slot_") for s in steps) == 6
    assert sum(s.startswith("(drive_") for s in steps) == 12  # to each block, and to the marker with it
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0
