"""The JSON Schemas of sbl's file formats, installed as ``sbl_rules.schemas``.

Read them with ``importlib.resources.files("sbl_rules.schemas")``; they are
generated from the pydantic file models (``python scripts/generate_schemas.py``).
"""
