"""Success rates, generalization factors and the summary from synthetic rows."""
import pytest

from lamp_pddl.evaluate.summary import generalization, per_task, render_summary, success_rates, times_by_objects

from eval_rows import row


def _rows():
    rs = []
    for seed, solved in ((0, (True, True)), (1, (True, False))):  # 100% and 50%: mean 75%, std 25%
        rs += [row(seed=seed, task="small", n_objects=1, success=solved[0]),
               row(seed=seed, task="large", n_objects=4, success=solved[1], total=8.0)]
    rs += [row(demos=80, seed=s, task=t, n_objects=k) for s in (0, 1) for t, k in (("small", 1), ("large", 4))]
    rs += [row(model="expert", seed=0, task=t, n_objects=k, total=2.0) for t, k in (("small", 1), ("large", 4))]
    return rs


def test_success_rate_mean_and_std_over_seeds():
    rates = {(s["model"], s["demos"]): s for s in success_rates(_rows())}
    assert list(rates) == [("learned", 40), ("learned", 80), ("expert", None)]
    assert rates[("learned", 40)]["mean"] == pytest.approx(0.75) and rates[("learned", 40)]["std"] == pytest.approx(0.25)
    assert rates[("learned", 80)]["mean"] == 1.0 and rates[("learned", 80)]["std"] == 0.0
    assert rates[("expert", None)]["seeds"] == 1 and rates[("expert", None)]["tasks"] == 2
    assert rates[("learned", 40)]["successful_demos"] == 20


def test_generalization_is_most_objects_solved_over_most_in_a_demo():
    gen = {g["demos"]: g for g in generalization(_rows())}
    assert gen[40]["mean"] == pytest.approx(2.5) and gen[40]["max"] == 4.0  # seeds: 4x and 1x
    assert gen[80]["mean"] == 4.0 and gen[80]["std"] == 0.0
    none = [row(task="a", success=False, train=3)]
    assert generalization(none)[0]["mean"] == 0.0


def test_per_task_counts_and_times():
    settings, tasks = per_task(_rows())
    assert [t["task"] for t in tasks] == ["small", "large"]
    assert tasks[1]["cells"][("learned", 40)] == (1, 2) and tasks[1]["cells"][("expert", None)] == (1, 1)
    cells = {(c["model"], c["n_objects"]): c for c in times_by_objects(_rows())}
    assert cells[("learned", 4)]["solves"] == 3 and cells[("learned", 4)]["median"] == 1.0
    assert cells[("learned", 4)]["max"] == 8.0 and cells[("expert", 4)]["median"] == 2.0


def test_summary_is_the_same_for_rows_in_any_order():
    rows = _rows()
    text = render_summary(rows, {"domain": "packing", "timeout": 120})
    assert text == render_summary(rows[::-1], {"timeout": 120, "domain": "packing"})
    assert "| learned | 40 (20) | 2 | 2 | 75% ± 25% |" in text
    assert "| large | 4 | 1/2 | 2/2 | 1/1 |" in text
    assert "| learned | timeout | 1 |" in text
    assert "paper: 4x" in text
