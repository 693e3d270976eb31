"""Figures and the README section from synthetic rows of two domains."""
import json

import pytest

from lamp_pddl.errors import InputError
from lamp_pddl.evaluate.figures import write_figures
from lamp_pddl.evaluate.records import append
from lamp_pddl.evaluate.report import BEGIN, END, write_report

from eval_rows import row


def _results(tmp_path, domain, objects):
    d = tmp_path / domain
    d.mkdir()
    (d / "config.json").write_text(json.dumps({"schema": "lamp_pddl.eval_config/1", "domain": domain,
                                               "timeout": 120.0}))
    append(d / "runs.jsonl", [row(domain=domain, demos=n, seed=s, task=f"t{k}", n_objects=k, train=1,
                                  success=(k <= objects or n == 80))
                              for n in (40, 80) for s in (0, 1, 2) for k in (1, 2, objects + 1)]
           + [row(domain=domain, model="expert", seed=s, task=f"t{k}", n_objects=k) for s in (0, 1, 2)
              for k in (1, 2, objects + 1)])
    return d


def test_figures_are_written_and_the_same_for_the_same_rows(tmp_path):
    rows = [row(demos=n, seed=s) for n in (40, 80) for s in (0, 1)] + [row(model="expert")]
    first = {p.name: p.read_bytes() for p in write_figures(rows, tmp_path / "a")}
    second = {p.name: p.read_bytes() for p in write_figures(rows, tmp_path / "b")}
    assert sorted(first) == ["generalization.png", "generalization.svg", "success_vs_demos.png",
                             "success_vs_demos.svg", "time_vs_objects.png", "time_vs_objects.svg"]
    assert first == second
    assert first["success_vs_demos.png"].startswith(b"\x89PNG") and b"<svg" in first["generalization.svg"]


def test_report_replaces_only_the_readme_section(tmp_path):
    dirs = [_results(tmp_path, "packing", 3), _results(tmp_path, "keva", 9)]
    readme = tmp_path / "README.md"
    readme.write_text(f"# Title\n\nintro\n\n{BEGIN}\nold table\n{END}\n\n## After\n")
    write_report(dirs, tmp_path / "docs" / "results", readme)
    text = readme.read_text()
    assert text.startswith("# Title\n\nintro\n\n" + BEGIN) and text.endswith(END + "\n\n## After\n")
    assert "old table" not in text
    # keva (sorted first): 80 demos solve all three tasks, 10 objects at most, one per demo
    assert "| keva | 80 (40) | 3 | 3 | 100% ± 0% | 100% ± 0% | 10.0x (10.0x) | 10x |" in text
    assert "| packing | 80 (40) | 3 | 3 |" in text and "(docs/results/generalization.png)" in text
    results = (tmp_path / "docs" / "results" / "results.md").read_text()
    assert "\n## Evaluation: keva" in results and "\n## Evaluation: packing" in results
    assert "\n### Success rate" in results and "\n# Evaluation" not in results
    before = text
    write_report(dirs, tmp_path / "docs" / "results", readme)
    assert readme.read_text() == before


def test_report_needs_the_markers_and_one_directory_per_domain(tmp_path):
    d = _results(tmp_path, "packing", 2)
    readme = tmp_path / "README.md"
    readme.write_text("# no section\n")
    with pytest.raises(InputError, match="add the two marker lines"):
        write_report([d], tmp_path / "out", readme)
    with pytest.raises(InputError, match="has no runs.jsonl"):
        write_report([tmp_path / "out"], tmp_path / "out2")
    with pytest.raises(InputError, match="two directories hold packing"):
        write_report([d, d], tmp_path / "out3")


def test_the_readme_section_and_results_md_are_what_the_committed_runs_give(tmp_path):
    from pathlib import Path

    from lamp_pddl.evaluate.report import load_results, readme_section

    root = Path(__file__).resolve().parents[2]
    dirs = sorted(p for p in (root / "docs" / "results" / "runs").iterdir() if (p / "runs.jsonl").is_file())
    assert dirs, "docs/results/runs/ holds the committed evaluation runs"
    assert readme_section(load_results(dirs), "docs/results") in (root / "README.md").read_text()
    write_report(dirs, tmp_path)
    assert (tmp_path / "results.md").read_text() == (root / "docs" / "results" / "results.md").read_text()
