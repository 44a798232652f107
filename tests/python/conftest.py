import os
from pathlib import Path

import pytest


@pytest.fixture
def source_dir():
    """The source tree (for the goldens and state hashes the C++ tests also use)."""
    return Path(os.environ.get("OPENSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
