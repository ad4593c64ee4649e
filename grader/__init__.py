"""cg-grader: a step-by-step autograder for the numerical side of a Computer Graphics course.

The pipeline flows one way: problem YAML (`grader.problem`) -> reference trace
(`reference`) -> parsed answer -> alignment -> scoring and diagnosis -> report or export.
Every stage is usable from Python; `grader.cli` only parses arguments and calls them.
"""

__version__ = "0.1.0"
