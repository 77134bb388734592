"""Package list: the operator app lives in operator/ but imports as operator_ui (see setup.cfg)."""

from setuptools import find_packages, setup

setup(
    packages=[
        *find_packages(include=["lcmtypes", "lcmtypes.*", "behaviors", "behaviors.*", "robot",
                                "robot.*"]),
        "operator_ui",
        *("operator_ui." + name for name in find_packages("operator")),
    ],
)
