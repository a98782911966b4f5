"""World models in files: YAML, JSON and the notation, chosen by extension.

Reading goes text → located plain data (:mod:`.yamlsafe`, :mod:`.jsonsafe`)
→ file model (:mod:`.filemodel`, validated with every problem located) →
:class:`~sbl_rules.model.WorldModel`. Writing goes the other way and is
canonical: the same model always gives the same bytes, clauses as canonical
notation strings, keys in a fixed order, rule fields at their default left
out, every header field written, and the learner section (when the model
has one) last.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any, Literal

import yaml

from ..errors import ModelFileError, Problem, SblError
from ..model import WorldModel
from .atomic import atomic_write
from .filemodel import FILE_KIND, FILE_MODELS, WorldModelV1
from .located import Locator, load_located, validate_located

__all__ = [
    "EXTENSIONS",
    "MAX_FILE_SIZE",
    "UnknownFormatError",
    "dumps",
    "dumps_json",
    "dumps_yaml",
    "format_of",
    "load_model",
    "loads",
    "loads_json",
    "loads_yaml",
    "model_from_located",
    "read_text",
    "save_model",
]

MAX_FILE_SIZE = 64 * 1024 * 1024
"""The largest model file read, in bytes (64 MiB); a string, in characters."""

Format = Literal["yaml", "json", "sbl"]

EXTENSIONS: dict[str, Format] = {".yaml": "yaml", ".yml": "yaml", ".json": "json", ".sbl": "sbl"}
"""The file extensions of world models and the format each names."""


class UnknownFormatError(SblError, ValueError):
    """A file name whose extension names no world-model format."""


def format_of(path: str | os.PathLike[str]) -> Format:
    """The format of ``path`` by its extension (``.yaml``, ``.yml``, ``.json``, ``.sbl``).

    Raises:
        UnknownFormatError: any other extension.
    """
    suffix = Path(path).suffix.lower()
    if suffix not in EXTENSIONS:
        shown = f"extension {suffix!r}" if suffix else "no extension"
        raise UnknownFormatError(f"{os.fspath(path)}: {shown}: expected .yaml, .yml, .json or .sbl")
    return EXTENSIONS[suffix]


def read_text(path: str | os.PathLike[str]) -> str:
    """The text of ``path``: at most :data:`MAX_FILE_SIZE` bytes of UTF-8 (a BOM is dropped).

    Raises:
        ModelFileError: the file is missing, unreadable, a directory, too
            large, or not UTF-8 (located at the first bad byte).
    """
    source = os.fspath(path)
    try:
        with open(path, "rb") as stream:
            data = stream.read(MAX_FILE_SIZE + 1)
    except IsADirectoryError:
        raise ModelFileError([Problem(source, 1, 1, "is a directory, not a model file")]) from None
    except OSError as error:
        raise ModelFileError([Problem(source, 1, 1, f"cannot read the file: {error.strerror or error}")]) from None
    if len(data) > MAX_FILE_SIZE:
        message = f"the file is larger than {MAX_FILE_SIZE // 2**20} MiB, the limit"
        raise ModelFileError([Problem(source, 1, 1, message)])
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        before = data[: error.start]
        line = before.count(b"\n") + 1
        column = len(before[before.rfind(b"\n") + 1 :].decode("utf-8", "replace")) + 1
        raise ModelFileError(
            [Problem(source, line, column, f"not UTF-8 text: byte 0x{data[error.start]:02x} cannot be decoded")]
        ) from None
    return text[1:] if text.startswith("\ufeff") else text


def _check_size(text: str, source: str) -> None:
    if not isinstance(text, str):
        raise TypeError(f"expected text (str), not {type(text).__name__}; decode bytes as UTF-8 first (read_text)")
    if len(text) > MAX_FILE_SIZE:
        raise ModelFileError([Problem(source, 1, 1, f"the text is longer than {MAX_FILE_SIZE} characters, the limit")])


def model_from_located(data: object, locator: Locator) -> WorldModel:
    """The world model in located ``data`` (from :func:`~.located.load_located`), every problem located."""
    early = list(locator.problems)
    if not isinstance(data, dict):
        found = "a list" if isinstance(data, tuple) else f"the value {data!r}"[:60]
        message = f"a world-model file holds a mapping (sbl: {FILE_KIND}, version: 1, ...), not {found}"
        raise ModelFileError([*early, locator.problem((), message)])
    kind = data.get("sbl")
    if isinstance(kind, str) and kind != FILE_KIND:
        message = f"not a world-model file: sbl is {kind!r}, a world model has sbl: {FILE_KIND}"
        raise ModelFileError([*early, locator.problem(("sbl",), message)])
    version = data.get("version")
    if type(version) is int and version not in FILE_MODELS:
        readable = ", ".join(str(v) for v in FILE_MODELS)
        message = f"unsupported format version {version}: this sbl reads version {readable}"
        raise ModelFileError([*early, locator.problem(("version",), message)])
    model_class = FILE_MODELS[version] if type(version) is int else WorldModelV1
    file_model = validate_located(model_class, data, locator)
    issues = file_model.issues()
    if issues:
        raise ModelFileError([locator.problem(path, message) for path, message in issues])
    return file_model.to_ast()


def loads_yaml(text: str, *, source: str = "<string>") -> WorldModel:
    """The world model in YAML ``text``.

    Raises:
        ModelFileError: every problem, ``SOURCE:LINE:COL: message``.
    """
    _check_size(text, source)
    data, locator = load_located(text, source, syntax="yaml")
    return model_from_located(data, locator)


def loads_json(text: str, *, source: str = "<string>") -> WorldModel:
    """The world model in JSON ``text``.

    Raises:
        ModelFileError: every problem, ``SOURCE:LINE:COL: message``.
    """
    _check_size(text, source)
    data, locator = load_located(text, source, syntax="json")
    return model_from_located(data, locator)


class _Flow(tuple):  # type: ignore[type-arg]
    """A list written in flow style, ``[a, b]``."""


class _FlowMap(dict):  # type: ignore[type-arg]
    """A mapping written in flow style, ``{a: 1}``."""


class _Dumper(yaml.SafeDumper):
    """PyYAML's safe dumper that also quotes what the YAML 1.2 core schema would not read as a string."""

    def increase_indent(self, flow: bool = False, indentless: bool = False) -> None:
        """Indent block sequences under their key, as people write them."""
        super().increase_indent(flow, False)


_Dumper.add_representer(_Flow, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", v, flow_style=True))
_Dumper.add_representer(_FlowMap, lambda d, v: d.represent_mapping("tag:yaml.org,2002:map", v, flow_style=True))
_Dumper.add_representer(tuple, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", v))
for _tag, _pattern, _first in (
    ("int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", "-+0123456789"),
    ("float", r"^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?$", "-+.0123456789"),
    ("float", r"^(?:[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", "-+."),
):
    _Dumper.add_implicit_resolver(f"tag:yaml.org,2002:{_tag}", re.compile(_pattern), list(_first))


def _yaml_data(data: dict[str, Any]) -> dict[str, Any]:
    data["actions"] = _Flow(data["actions"])
    data["priority"] = _Flow(data["priority"])
    data["provenance"] = _FlowMap(data["provenance"])
    for rule in data["rules"]:
        if "sources" in rule:
            rule["sources"] = _Flow(rule["sources"])
        for name in ("before_past", "after_past"):
            _yaml_observation(rule.get(name))
    learner = data.get("learner")
    if learner is not None:
        for name in ("observation", "goal_scene", "plan_failed_at"):
            _yaml_observation(learner.get(name))
        for step in learner.get("plan", ()):
            step["rules"] = _Flow(step["rules"])
            _yaml_observation(step["expected"])
            if "uncertain" in step:
                step["uncertain"] = _Flow(step["uncertain"])
        for transition in learner.get("failed_transitions", ()):
            _yaml_observation(transition["before"])
            transition["rules"] = _Flow(transition["rules"])
        for instance in learner.get("experience", ()):
            _yaml_observation(instance["before"])
            _yaml_observation(instance["after"])
        if "operator_counts" in learner:
            learner["operator_counts"] = [_FlowMap(count) for count in learner["operator_counts"]]
        if "environment" in learner:
            _yaml_environment(learner["environment"])
    return data


def _yaml_environment(environment: dict[str, Any]) -> None:
    """Write the environment's streams, features and observations in flow style, in place."""
    for name in ("actuation", "sensing", "placing", "reseeding"):
        environment[name] = _FlowMap(environment[name])
    _yaml_observation(environment["observation"])
    if "features" in environment:
        environment["features"] = [
            _FlowMap(feature, colour=_Flow(feature["colour"]), rgb=_Flow(feature["rgb"]))
            for feature in environment["features"]
        ]
    for scene in environment.get("goal_scenes", {}).values():
        _yaml_observation(scene)
    operator = environment.get("operator")
    if operator is not None:
        operator["rng"] = _FlowMap(operator["rng"])
        if "pending" in operator:
            operator["pending"] = _Flow(operator["pending"])


def _yaml_observation(observation: dict[str, Any] | None) -> None:
    """Write each feature's attributes and the sensors of ``observation`` in flow style, in place."""
    if observation is None:
        return
    for feature, state in observation.get("features", {}).items():
        observation["features"][feature] = _FlowMap(state)
    if "sensors" in observation:
        observation["sensors"] = _FlowMap(observation["sensors"])


def dumps_yaml(model: WorldModel) -> str:
    """The canonical YAML text of ``model`` (see ``docs/file-format.md``)."""
    data = _yaml_data(WorldModelV1.from_ast(model).to_data())
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, default_flow_style=False, width=2**30)


def dumps_json(model: WorldModel) -> str:
    """The canonical JSON text of ``model``: two-space indents, a final newline."""
    data = WorldModelV1.from_ast(model).to_data()
    return json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n"


def loads(text: str, format: Format, *, source: str = "<string>") -> WorldModel:
    """The world model in ``text`` of ``format`` (``yaml``, ``json`` or ``sbl``)."""
    if format == "yaml":
        return loads_yaml(text, source=source)
    if format == "json":
        return loads_json(text, source=source)
    from ..notation import loads_sbl

    _check_size(text, source)
    return loads_sbl(text, source=source)


def dumps(model: WorldModel, format: Format) -> str:
    """The canonical text of ``model`` in ``format`` (``yaml``, ``json`` or ``sbl``)."""
    if format == "yaml":
        return dumps_yaml(model)
    if format == "json":
        return dumps_json(model)
    from ..notation import dumps_sbl

    return dumps_sbl(model)


def load_model(path: str | os.PathLike[str]) -> WorldModel:
    """The world model in the file ``path``, by its extension.

    Raises:
        UnknownFormatError: the extension names no format.
        ModelFileError: the file cannot be read or holds no valid model.
        NotationError: a ``.sbl`` file with a syntax error.
    """
    return loads(read_text(path), format_of(path), source=os.fspath(path))


def save_model(model: WorldModel, path: str | os.PathLike[str]) -> None:
    """Write ``model`` to ``path`` atomically, in the format of its extension.

    Raises:
        UnknownFormatError: the extension names no format.
        OSError: the file could not be written; an old file is unchanged.
    """
    atomic_write(path, dumps(model, format_of(path)))
