"""Benchmark domains of the paper (installed as ``lamp_pddl.domains``).

Each domain module exposes ``DOMAIN``, an object following :class:`lamp_pddl.domains.base.Domain`.
Domains are imported lazily by name, like backends.
"""
from __future__ import annotations

import importlib

DOMAIN_MODULES = {
    "cafe": "lamp_pddl.domains.cafe",
    "dinner": "lamp_pddl.domains.dinner",
    "jenga": "lamp_pddl.domains.jenga",
    "keva": "lamp_pddl.domains.keva",
    "packing": "lamp_pddl.domains.packing",
}


def domain_names() -> list[str]:
    return sorted(DOMAIN_MODULES)


def get_domain(name: str):
    from lamp_pddl.errors import InputError

    if name not in DOMAIN_MODULES:
        raise InputError("domain", f"unknown domain {name!r}", f"use one of {', '.join(domain_names())}")
    return importlib.import_module(DOMAIN_MODULES[name]).DOMAIN
