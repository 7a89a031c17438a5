"""Paths of the checkout under test (tests run its own code and its own LIGGGHTS inputs)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
IN_HCS = ROOT / "liggghts_inputs" / "in.hcs"
IN_BINARY = ROOT / "liggghts_inputs" / "in.binary"
