"""What the benchmarks that plan on one model share: its command-line options and loading it.

A model is ``--model`` (a learned model directory or ``expert:DOMAIN``) or, without it, one learned
from ``DATA/<domain><n>`` (the dataset must exist). Imported by sibling scripts run as
``python benchmarks/NAME.py`` (their folder is on ``sys.path``)."""
import argparse
import tempfile
from pathlib import Path


def add_model_args(ap: argparse.ArgumentParser, domain: str) -> None:
    """``--domain`` (default ``domain``), ``--model``, ``--tasks``, ``--n`` and ``--data``."""
    ap.add_argument("--domain", default=domain)
    ap.add_argument("--model", default="", help="a model directory or expert:DOMAIN (default: learn one)")
    ap.add_argument("--tasks", default="", help="comma-separated test task names")
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--data", default=str(Path(tempfile.gettempdir()) / "lamp_bench"))


def load_model(args):
    """The model ``add_model_args``'s options name."""
    from lamp_pddl.expert import load_any_model
    from lamp_pddl.learn.pipeline import learn

    if args.model:
        return load_any_model(args.model)
    return learn(Path(args.data) / f"{args.domain}{args.n}", quiet=True)[0]
