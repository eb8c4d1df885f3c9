from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

DB = ROOT / "aircraft_db"


@pytest.fixture
def db() -> Path:
    return DB
