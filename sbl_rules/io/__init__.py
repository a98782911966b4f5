"""World models in files: YAML, JSON and ``.sbl``, read safely with every problem located.

``load_model`` and ``save_model`` choose the format by extension; the
``loads_*`` and ``dumps_*`` functions work on text. Dumping is canonical and
writes are atomic. ``load_located`` and ``validate_located`` are the reusable
core for any other pydantic-described YAML or JSON file format (world files).
The format itself is described in ``docs/file-format.md``.

>>> from sbl_rules import Condition, Prediction, Rule, WorldModel
>>> rule = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"))
>>> model = WorldModel(actions=("FORWARD",), rules=(rule,))
>>> loads_yaml(dumps_yaml(model)) == model
True
"""

from .atomic import atomic_write
from .dot import dumps_dot
from .formats import (
    EXTENSIONS,
    MAX_FILE_SIZE,
    UnknownFormatError,
    dumps,
    dumps_json,
    dumps_yaml,
    format_of,
    load_model,
    loads,
    loads_json,
    loads_yaml,
    model_from_located,
    read_text,
    save_model,
)
from .jsonsafe import MAX_JSON_NESTING
from .located import Locator, Span, custom_error, load_located, validate_located
from .positions import rule_positions
from .yamlsafe import MAX_ALIAS_NODES, MAX_NESTING

__all__ = [
    "EXTENSIONS",
    "MAX_ALIAS_NODES",
    "MAX_FILE_SIZE",
    "MAX_JSON_NESTING",
    "MAX_NESTING",
    "Locator",
    "Span",
    "UnknownFormatError",
    "atomic_write",
    "custom_error",
    "dumps",
    "dumps_dot",
    "dumps_json",
    "dumps_yaml",
    "format_of",
    "load_located",
    "load_model",
    "loads",
    "loads_json",
    "loads_yaml",
    "model_from_located",
    "read_text",
    "rule_positions",
    "save_model",
    "validate_located",
]
