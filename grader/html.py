"""The one Jinja2 environment of the project: templates are package data, every value is
autoescaped, and a misspelt variable is an error instead of a blank."""

from __future__ import annotations

from functools import lru_cache
from typing import Any


@lru_cache(maxsize=1)
def environment() -> Any:
    import jinja2  # heavy: only reports need it

    from grader.cells import format_value

    env = jinja2.Environment(
        loader=jinja2.PackageLoader("grader", "templates"),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["value"] = format_value
    return env


def render_page(template: str, **context: Any) -> str:
    return environment().get_template(template).render(**context)
