"""The code digest recorded with evaluation rows: stable, sensitive to every source file, layout-free."""
import shutil

from lamp_pddl.provenance import DIGEST_LENGTH, code_digest, package_roots, source_files, tree_digest


def _tree(tmp_path):
    pkg = tmp_path / "src" / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("x = 1\n")
    (pkg / "sub" / "domain.pddl").write_text("(define (domain d))\n")
    (pkg / "sub" / "expert.yaml").write_text("a: 1\n")
    (pkg / "notes.txt").write_text("not source\n")
    (pkg / "__pycache__").mkdir()
    (pkg / "__pycache__" / "m.py").write_text("cached\n")
    return pkg


def test_the_digest_covers_source_files_only_and_is_the_same_when_read_again(tmp_path):
    pkg = _tree(tmp_path)
    assert [p.relative_to(pkg).as_posix() for p in source_files(pkg)] == [
        "__init__.py", "sub/domain.pddl", "sub/expert.yaml"]
    first = tree_digest({"pkg": pkg})
    assert len(first) == DIGEST_LENGTH and first == tree_digest({"pkg": pkg})
    (pkg / "notes.txt").write_text("edited\n")
    (pkg / "__pycache__" / "m.py").write_text("recompiled\n")
    assert tree_digest({"pkg": pkg}) == first


def test_editing_renaming_or_moving_a_file_changes_the_digest(tmp_path):
    pkg = _tree(tmp_path)
    first = tree_digest({"pkg": pkg})
    (pkg / "sub" / "expert.yaml").write_text("a: 2\n")
    edited = tree_digest({"pkg": pkg})
    (pkg / "sub" / "expert.yaml").rename(pkg / "sub" / "expert2.yaml")
    renamed = tree_digest({"pkg": pkg})
    (pkg / "sub" / "expert2.yaml").rename(pkg / "expert2.yaml")
    moved = tree_digest({"pkg": pkg})
    assert len({first, edited, renamed, moved}) == 4
    assert tree_digest({"other": pkg}) != moved  # a file is named by its tree too


def test_a_subpackage_inside_or_beside_the_package_gives_one_digest(tmp_path):
    pkg = _tree(tmp_path)
    beside = tmp_path / "src" / "plugins"
    beside.mkdir()
    (beside / "__init__.py").write_text("y = 2\n")
    apart = tree_digest({"pkg": pkg, "pkg.plugins": beside})
    inside = pkg / "plugins"
    shutil.copytree(beside, inside)
    assert tree_digest({"pkg": pkg, "pkg.plugins": inside}, {"pkg": (inside,)}) == apart


def test_the_running_code_has_one_digest_over_its_three_packages():
    roots = package_roots()
    assert sorted(roots) == ["lamp_pddl", "lamp_pddl.backends", "lamp_pddl.domains"]
    assert any(p.suffix == ".pddl" for p in source_files(roots["lamp_pddl.domains"]))  # expert models count
    assert code_digest() == code_digest() and len(code_digest()) == DIGEST_LENGTH


def test_an_installed_layout_hashes_like_the_checkout(tmp_path, monkeypatch):
    """A wheel puts backends/ and domains/ inside lamp_pddl/; the checkout keeps them beside it."""
    import lamp_pddl.provenance as prov

    checkout = package_roots()
    wheel = tmp_path / "site-packages" / "lamp_pddl"
    shutil.copytree(checkout["lamp_pddl"], wheel, ignore=shutil.ignore_patterns("__pycache__"))
    for name, sub in (("lamp_pddl.backends", "backends"), ("lamp_pddl.domains", "domains")):
        shutil.copytree(checkout[name], wheel / sub, ignore=shutil.ignore_patterns("__pycache__"), dirs_exist_ok=True)
    installed = {"lamp_pddl": wheel, "lamp_pddl.backends": wheel / "backends", "lamp_pddl.domains": wheel / "domains"}
    expected = code_digest()
    monkeypatch.setattr(prov, "package_roots", lambda: installed)
    prov.code_digest.cache_clear()
    try:
        assert prov.code_digest() == expected
        (wheel / "domains" / "extra.py").write_text("# an edit in a subpackage\n")
        prov.code_digest.cache_clear()
        assert prov.code_digest() != expected
    finally:
        prov.code_digest.cache_clear()
