"""Dependencies point one way: sbl_rules imports no numpy, simulator, solver or engine; the engine core no world."""

import subprocess
import sys

FORBIDDEN = ("numpy", "cv2", "pymunk", "z3", "gymnasium", "sbl_engine")


def _modules_after(statement: str) -> set[str]:
    code = f"import sys; {statement}; print('\\n'.join(sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return set(out.split())


def test_sbl_rules_pulls_in_no_heavy_or_engine_module():
    loaded = _modules_after("import sbl_rules, sbl_rules.walkers, sbl_rules.notation, sbl_rules.io")
    assert "sbl_rules" in loaded
    assert not {m for m in loaded if m.split(".")[0] in FORBIDDEN}


def test_engine_core_does_not_import_the_robot_adapter():
    loaded = _modules_after(
        "import sbl_engine, sbl_engine.logic, sbl_engine.semantics, sbl_engine.prover, sbl_engine.learner,"
        " sbl_engine.planning, sbl_engine.symbolic_world, sbl_engine.environment"
    )
    assert not {m for m in loaded if m.startswith("sbl_engine.robot") or m.split(".")[0] in ("cv2", "pymunk")}


def test_engine_core_does_not_import_gymnasium_or_its_worlds():
    loaded = _modules_after(
        "import sbl_engine, sbl_engine.logic, sbl_engine.semantics, sbl_engine.prover, sbl_engine.learner,"
        " sbl_engine.planning, sbl_engine.symbolic_world, sbl_engine.environment"
    )
    assert not {m for m in loaded if m.startswith("sbl_engine.gym") or m.split(".")[0] in ("gymnasium", "minigrid")}


def test_the_gymnasium_adapter_imports_minigrid_only_when_a_minigrid_world_is_made():
    loaded = _modules_after("import sbl_engine.gym")
    assert "gymnasium" in loaded and "sbl_engine.learner" in loaded
    assert not {m for m in loaded if m.split(".")[0] == "minigrid" or m.startswith("sbl_engine.robot")}


def test_the_gymnasium_adapter_imports_miniworld_and_its_opengl_only_when_a_miniworld_world_is_made():
    loaded = _modules_after("import sbl_engine.gym")
    assert "sbl_engine.gym.miniworld_view" in loaded
    assert not {m for m in loaded if m.split(".")[0] in ("miniworld", "pyglet")}
