"""World files shipped with sbl (``box.yaml`` and its variants), installed as ``sbl_engine.worlds``."""
