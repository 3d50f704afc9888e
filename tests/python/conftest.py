# SPDX-License-Identifier: MIT
import os
import pathlib

import pytest

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def here():
    return HERE


@pytest.fixture
def program():
    import debond
    return os.environ.get("DEBOND_PROGRAM") or debond._paths.program
