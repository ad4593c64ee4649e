"""Safe, bounded loading of instructor-written YAML, with a source position for every value.

`load_yaml` never constructs arbitrary objects: PyYAML only *composes* the text into a
node graph (`yaml.SafeLoader`'s composer, which creates nothing but `yaml.nodes.Node`
objects), and this module then builds plain Python values from the nodes itself:

* only the standard tags are accepted: str, int, float, bool, null, seq and map
  (``tag:yaml.org,2002:...``); any other tag (``!!python/...``, ``!!binary``, ``!!set``,
  ``!!omap``, ``!!timestamp``, ``!custom``) is a `ProblemError` naming the tag;
* implicit resolution is PyYAML's YAML 1.1 one, except that a plain scalar that would
  resolve to a timestamp (``2024-01-01``) stays a ``str`` (as does a lone ``=``).
  So ``yes``/``off`` are booleans, ``010`` is octal 8, and ``1e3`` is a string (YAML 1.1
  floats need a dot, and a signed exponent); an explicit ``!!float 1e3`` is a number;
* an int is a Python ``int``; a finite float is a `fractions.Fraction` built exactly from
  its text (``0.1`` is ``Fraction(1, 10)``); ``.inf``, ``-.inf`` and ``.nan`` are floats;
* merge keys (``<<: *base`` or ``<<: [*a, *b]``) follow PyYAML: explicit keys win, and in
  a list the earlier mapping wins;
* duplicate keys are an error (PyYAML silently keeps the last one), as are mapping keys
  that are lists or mappings.

It is bounded: the input size is checked before parsing; parsing stops once more than
``max_nodes`` nodes are written; the number of values after alias expansion (keys
count, and every visit through an alias counts again) is then computed on the node
graph before anything is built, so a "billion laughs" file is refused at once; nesting
deeper than ``max_depth`` collections (textually or through aliases) and recursive
aliases are refused. Every exception a bad file can cause is a `ProblemError` whose
``str`` is ``path:line:column: message``.

Marks convention: ``marks[path]`` is the 1-based ``(line, column)`` where the value at
``path`` is written (``()`` is the root; a path is the tuple of mapping keys and list
indices leading to the value):

* for a mapping entry whose value is a *block* mapping or list starting on a later line
  than its key (``given:`` followed by an indented block), it is the position of the
  KEY, which is where a reader looks; otherwise it is where the value node starts;
* for a value written as an alias (``*name``), it is the position of the alias; values
  inside the aliased or merged content point where that content is written (at the
  anchor);
* keys themselves have no entry of their own.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

import yaml
from yaml.composer import ComposerError
from yaml.events import AliasEvent, MappingStartEvent, SequenceStartEvent, StreamEndEvent
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode
from yaml.reader import ReaderError

from grader.errors import ProblemError

__all__ = ["Marks", "load_yaml", "locate"]

Marks = dict[tuple, tuple[int, int]]

_YAML = "tag:yaml.org,2002:"
_STR = _YAML + "str"
_INT = _YAML + "int"
_FLOAT = _YAML + "float"
_BOOL = _YAML + "bool"
_NULL = _YAML + "null"
_SEQ = _YAML + "seq"
_MAP = _YAML + "map"
_MERGE = _YAML + "merge"
_SCALAR_TAGS = frozenset({_STR, _INT, _FLOAT, _BOOL, _NULL, _MERGE})
_IMPLICIT_AS_STR = frozenset({_YAML + "timestamp", _YAML + "value"})

#: Longest int or float literal accepted (bounds the cost of exact conversion).
MAX_NUMBER_CHARS = 1000
#: Largest decimal exponent accepted in a float literal (``1e1000``).
MAX_EXPONENT = 1000

_DECIMAL = re.compile(r"(\d*)(?:\.(\d*))?(?:e([-+]?\d+))?")
_KIND_NAMES = {ScalarNode: "a single value", SequenceNode: "a list", MappingNode: "a mapping"}


def _pos(mark: yaml.Mark) -> tuple[int, int]:
    return mark.line + 1, mark.column + 1


def _tag_name(tag: str) -> str:
    return "!!" + tag[len(_YAML):] if tag.startswith(_YAML) else tag


class _Loader(yaml.SafeLoader):
    """A SafeLoader used only to compose nodes, never to construct objects.

    It limits collection nesting (the composer is recursive) and the number of nodes
    written (parsing is slow, so a huge flat file is stopped early), remembers where
    each alias is written, and resolves implicit timestamps as plain strings.
    """

    def __init__(self, text: str, source: str, max_nodes: int, max_depth: int) -> None:
        super().__init__(text)
        self.source = source
        self.max_nodes = max_nodes
        self.max_depth = max_depth
        self.count = 0
        self.depth = 0
        # (id(parent node), index in parent.value, 0 for a key / 1 for a value) -> mark
        self.alias_marks: dict[tuple[int, int, int], yaml.Mark] = {}

    def resolve(self, kind: type, value: Any, implicit: Any) -> str:
        tag = super().resolve(kind, value, implicit)
        return _STR if tag in _IMPLICIT_AS_STR else tag

    def compose_node(self, parent: Node | None, index: Any) -> Node:
        event = self.peek_event()
        self.count += 1
        if self.count > self.max_nodes:
            line, column = _pos(event.start_mark)
            raise ProblemError(f"too many values (more than {self.max_nodes})",
                               source=self.source, line=line, column=column)
        if isinstance(event, AliasEvent) and parent is not None:
            if isinstance(parent, MappingNode):
                slot = (id(parent), len(parent.value), 0 if index is None else 1)
            else:
                slot = (id(parent), index, 1)
            self.alias_marks[slot] = event.start_mark
        nested = isinstance(event, (SequenceStartEvent, MappingStartEvent))
        if nested:
            self.depth += 1
            if self.depth > self.max_depth:
                line, column = _pos(event.start_mark)
                raise ProblemError(f"nesting is too deep (more than {self.max_depth} levels)",
                                   source=self.source, line=line, column=column)
        try:
            return super().compose_node(parent, index)
        finally:
            if nested:
                self.depth -= 1


def load_yaml(data: str | bytes, *, source: str, max_bytes: int = 1_048_576,
              max_nodes: int = 100_000, max_depth: int = 100) -> tuple[Any, Marks]:
    """Load one YAML document safely; return ``(value, marks)``.

    ``marks`` maps every path (a tuple of keys / list indices from the root, ``()`` for
    the root) to the 1-based ``(line, column)`` where that value starts (see the module
    docstring for the exact convention). ``source`` names the file in error messages.
    Any problem with the text raises `ProblemError` with ``line``/``column`` set when
    known; ``max_bytes`` bounds the encoded size, ``max_nodes`` the number of values
    after alias expansion (keys count too), ``max_depth`` the nesting of collections.

    >>> value, marks = load_yaml("kind: dda_line\\ngiven:\\n  start: [2, 0.5]\\n",
    ...                          source="p.yaml")
    >>> value
    {'kind': 'dda_line', 'given': {'start': [2, Fraction(1, 2)]}}
    >>> marks[('given',)], marks[('given', 'start', 1)]
    ((2, 1), (3, 14))
    >>> try:
    ...     load_yaml("given: !!python/name:os.system ''\\n", source="p.yaml")
    ... except ProblemError as err:
    ...     print(err)
    p.yaml:1:8: tag '!!python/name:os.system' is not allowed (plain YAML only)
    """
    if isinstance(data, (bytearray, memoryview)):
        data = bytes(data)
    if not isinstance(data, (str, bytes)):
        raise TypeError(f"load_yaml() needs str or bytes, not {type(data).__name__}")
    try:
        text = _decode(data, source, max_bytes)
        return _load_text(text, source, max_nodes, max_depth)
    except ProblemError:
        raise
    except yaml.MarkedYAMLError as exc:
        raise _marked_error(exc, source) from exc
    except yaml.YAMLError as exc:
        raise ProblemError(f"YAML error: {exc}", source=source) from exc
    except RecursionError as exc:
        raise ProblemError("nesting is too deep", source=source) from exc
    except Exception as exc:  # the contract: nothing but ProblemError escapes
        raise ProblemError(f"could not read the YAML file ({type(exc).__name__}: {exc})",
                           source=source) from exc


def locate(marks: Marks, path: Sequence) -> tuple[int, int] | None:
    """``(line, column)`` of the longest prefix of ``path`` present in ``marks``, or None.

    An error about a missing key inside ``given`` thus points at the ``given`` mapping.

    >>> marks = {(): (1, 1), ('given',): (2, 1), ('given', 'start'): (3, 3)}
    >>> locate(marks, ('given', 'start')), locate(marks, ['given', 'end', 0])
    ((3, 3), (2, 1))
    >>> locate({}, ('given',)) is None
    True
    """
    parts = tuple(path)
    for end in range(len(parts), -1, -1):
        try:
            found = marks.get(parts[:end])
        except TypeError:  # an unhashable path element cannot be a key of marks
            continue
        if found is not None:
            return found
    return None


# --------------------------------------------------------------------------- decoding


def _decode(data: str | bytes, source: str, max_bytes: int) -> str:
    if isinstance(data, str):
        size = len(data.encode("utf-8", "surrogatepass"))
    else:
        size = len(data)
    if size > max_bytes:
        raise ProblemError(f"file is too large ({size} bytes, at most {max_bytes})",
                           source=source)
    if isinstance(data, str):
        text = data
    elif data.startswith((b"\x00\x00\xfe\xff", b"\xff\xfe\x00\x00")):
        text = _decode_bom(data, "utf-32", source)
    elif data.startswith((b"\xfe\xff", b"\xff\xfe")):
        text = _decode_bom(data, "utf-16", source)
    else:
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            start = exc.start
            line_start = data.rfind(b"\n", 0, start) + 1
            before = data[line_start:start].decode("utf-8", "replace").lstrip("\ufeff")
            raise ProblemError(f"not UTF-8 text (byte 0x{data[start]:02x} cannot be decoded)",
                               source=source, line=data.count(b"\n", 0, start) + 1,
                               column=len(before) + 1) from None
    return text[1:] if text.startswith("\ufeff") else text


def _decode_bom(data: bytes, encoding: str, source: str) -> str:
    try:
        return data.decode(encoding)
    except UnicodeDecodeError:
        raise ProblemError(f"not valid {encoding.upper()} text", source=source) from None


# --------------------------------------------------------------------------- errors


def _marked_error(exc: yaml.MarkedYAMLError, source: str) -> ProblemError:
    mark = exc.problem_mark or exc.context_mark
    kind = "YAML error" if isinstance(exc, ComposerError) else "YAML syntax error"
    message = f"{kind}: {exc.problem or exc.context or 'invalid YAML'}"
    first = exc.context_mark
    if exc.problem == "second occurrence" and exc.context and first is not None:
        anchor = exc.context.split(";")[0]  # "found duplicate anchor 'a'; first occurrence"
        message = f"{kind}: {anchor} (first at line {first.line + 1})"
    elif exc.problem and exc.context:
        where = exc.context_mark
        message += f" ({exc.context}" + (f" at line {where.line + 1})" if where else ")")
    if mark is None:
        return ProblemError(message, source=source)
    line, column = _pos(mark)
    return ProblemError(message, source=source, line=line, column=column)


def _reader_error(exc: ReaderError, text: str, source: str) -> ProblemError:
    char = exc.character
    code = ord(char) if isinstance(char, str) else int(char)
    pos = max(0, min(exc.position, len(text)))
    line = text.count("\n", 0, pos) + 1
    column = pos - (text.rfind("\n", 0, pos) + 1) + 1
    return ProblemError(f"YAML syntax error: character U+{code:04X} is not allowed in YAML text",
                        source=source, line=line, column=column)


# --------------------------------------------------------------------------- loading


def _load_text(text: str, source: str, max_nodes: int, max_depth: int) -> tuple[Any, Marks]:
    try:
        loader = _Loader(text, source, max_nodes, max_depth)
    except ReaderError as exc:
        raise _reader_error(exc, text, source) from exc
    try:
        loader.get_event()  # StreamStartEvent
        if loader.check_event(StreamEndEvent):
            raise ProblemError("the file is empty", source=source)
        root = loader.compose_document()
        if not loader.check_event(StreamEndEvent):
            line, column = _pos(loader.peek_event().start_mark)
            raise ProblemError("more than one YAML document (only one is allowed)",
                               source=source, line=line, column=column)
    finally:
        loader.dispose()
    if (isinstance(root, ScalarNode) and root.tag == _NULL and root.value == ""
            and root.style is None):
        raise ProblemError("the file is empty", source=source)
    _check_graph(root, loader, max_nodes, max_depth)
    marks: Marks = {(): _pos(root.start_mark)}
    value = _Builder(loader).build(root, (), marks)
    return value, marks


def _children(node: Node) -> list[tuple[Node, tuple[int, int, int]]]:
    """The child nodes of ``node`` with their alias slots (see `_Loader.alias_marks`)."""
    if isinstance(node, SequenceNode):
        return [(item, (id(node), i, 1)) for i, item in enumerate(node.value)]
    if isinstance(node, MappingNode):
        out = []
        for i, (key, value) in enumerate(node.value):
            out.append((key, (id(node), i, 0)))
            out.append((value, (id(node), i, 1)))
        return out
    return []


def _check_graph(root: Node, loader: _Loader, max_nodes: int, max_depth: int) -> None:
    """Refuse recursive aliases, and too many values or too deep nesting after expansion.

    An iterative post-order walk over the node graph, memoised per node, so the cost is
    that of the graph (what was written), not of its alias expansion.
    """
    source = loader.source
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    open_nodes: set[int] = set()
    stack: list[tuple[Node, bool, tuple[int, int, int] | None]] = [(root, False, None)]
    while stack:
        node, finished, slot = stack.pop()
        key = id(node)
        children = _children(node)
        if finished:
            open_nodes.discard(key)
            total = 1 + sum(size[id(child)] for child, _ in children)
            level = 0
            if not isinstance(node, ScalarNode):
                level = 1 + max((depth[id(child)] for child, _ in children), default=0)
            size[key] = min(total, max_nodes + 1)
            depth[key] = level
            line, column = _pos(node.start_mark)
            if total > max_nodes:
                raise ProblemError(
                    f"too many nodes after alias expansion (more than {max_nodes}): "
                    "refusing a possible YAML bomb", source=source, line=line, column=column)
            if level > max_depth:
                raise ProblemError(f"nesting is too deep through aliases (more than {max_depth}"
                                   " levels)", source=source, line=line, column=column)
            continue
        if key in size:
            continue
        if key in open_nodes:
            at = loader.alias_marks.get(slot) if slot is not None else None
            line, column = _pos(at or node.start_mark)
            anchor_line = node.start_mark.line + 1
            raise ProblemError(f"recursive alias: the value anchored at line {anchor_line} "
                               "contains an alias to itself", source=source, line=line,
                               column=column)
        open_nodes.add(key)
        stack.append((node, True, slot))
        for child, child_slot in reversed(children):
            if id(child) not in size:
                stack.append((child, False, child_slot))


class _Builder:
    """Builds plain Python values from a checked node graph, recording marks."""

    def __init__(self, loader: _Loader) -> None:
        self.loader = loader
        self.source = loader.source

    def error(self, message: str, mark: yaml.Mark) -> ProblemError:
        line, column = _pos(mark)
        return ProblemError(message, source=self.source, line=line, column=column)

    def mark_of(self, slot: tuple[int, int, int], node: Node) -> yaml.Mark:
        return self.loader.alias_marks.get(slot) or node.start_mark

    def check_tag(self, node: Node, *allowed: str) -> None:
        tag = node.tag
        if tag in allowed:
            return
        if tag in _SCALAR_TAGS or tag in (_SEQ, _MAP):
            raise self.error(f"tag {_tag_name(tag)!r} cannot be used on "
                             f"{_KIND_NAMES[type(node)]}", node.start_mark)
        raise self.error(f"tag {_tag_name(tag)!r} is not allowed (plain YAML only)",
                         node.start_mark)

    def build(self, node: Node, path: tuple, marks: Marks) -> Any:
        """The value of ``node``; records marks for everything below ``path``."""
        if isinstance(node, ScalarNode):
            return self.scalar(node)
        if isinstance(node, SequenceNode):
            self.check_tag(node, _SEQ)
            items = []
            for i, item in enumerate(node.value):
                marks[path + (i,)] = _pos(self.mark_of((id(node), i, 1), item))
                items.append(self.build(item, path + (i,), marks))
            return items
        self.check_tag(node, _MAP)
        return self.mapping(node, path, marks)

    def scalar(self, node: ScalarNode) -> Any:
        self.check_tag(node, *_SCALAR_TAGS)
        tag, text = node.tag, node.value
        if tag in (_STR, _MERGE):  # a '<<' that is not a mapping key is just a string
            return text
        if tag == _NULL:
            return None
        if tag == _BOOL:
            try:
                return self.loader.construct_yaml_bool(node)
            except (KeyError, AttributeError):
                raise self.error(f"invalid bool value {text!r}", node.start_mark) from None
        if len(text) > MAX_NUMBER_CHARS:
            raise self.error(f"number is too long ({len(text)} characters, at most "
                             f"{MAX_NUMBER_CHARS})", node.start_mark)
        if tag == _INT:
            try:
                return self.loader.construct_yaml_int(node)
            except (ValueError, IndexError):
                raise self.error(f"invalid int value {text!r}", node.start_mark) from None
        try:
            return _exact_float(text)
        except ValueError as exc:
            raise self.error(str(exc), node.start_mark) from None

    def key(self, node: Node, mark: yaml.Mark) -> Any:
        if not isinstance(node, ScalarNode):
            raise self.error(f"a mapping key must be a single value, not "
                             f"{_KIND_NAMES[type(node)]}", mark)
        return self.scalar(node)

    def mapping(self, node: MappingNode, path: tuple, marks: Marks) -> dict:
        explicit: dict[Any, Any] = {}
        key_marks: dict[Any, yaml.Mark] = {}
        merged: dict[Any, Any] = {}
        merged_marks: dict[Any, list[tuple[tuple, tuple[int, int]]]] = {}
        for i, (key_node, value_node) in enumerate(node.value):
            key_mark = self.mark_of((id(node), i, 0), key_node)
            if isinstance(key_node, ScalarNode) and key_node.tag == _MERGE:
                self.merge(value_node, self.mark_of((id(node), i, 1), value_node),
                           merged, merged_marks)
                continue
            key = self.key(key_node, key_mark)
            if key in key_marks:
                first = key_marks[key].line + 1
                raise self.error(f"duplicate key {key_node.value!r} (first at line {first})",
                                 key_mark)
            key_marks[key] = key_mark
            value_slot = (id(node), i, 1)
            value_mark = self.mark_of(value_slot, value_node)
            if (value_slot not in self.loader.alias_marks
                    and not isinstance(value_node, ScalarNode) and not value_node.flow_style
                    and value_mark.line > key_mark.line):
                value_mark = key_mark  # `given:` followed by an indented block
            marks[path + (key,)] = _pos(value_mark)
            explicit[key] = self.build(value_node, path + (key,), marks)
        if not merged:
            return explicit
        result = dict(merged)
        for key, entries in merged_marks.items():
            if key not in explicit:
                for rel, mark in entries:
                    marks[path + rel] = mark
        result.update(explicit)
        return result

    def merge(self, value_node: Node, mark: yaml.Mark, merged: dict,
              merged_marks: dict[Any, list[tuple[tuple, tuple[int, int]]]]) -> None:
        """Apply one ``<<`` entry: a mapping, or a list of mappings (earlier ones win)."""
        if isinstance(value_node, MappingNode):
            sources = [(value_node, mark)]
        elif isinstance(value_node, SequenceNode):
            self.check_tag(value_node, _SEQ)
            sources = [(item, self.mark_of((id(value_node), i, 1), item))
                       for i, item in enumerate(value_node.value)]
        else:
            sources = [(value_node, mark)]
        for source_node, source_mark in reversed(sources):
            if not isinstance(source_node, MappingNode):
                raise self.error("a merge key '<<' needs a mapping or a list of mappings, "
                                 f"not {_KIND_NAMES[type(source_node)]}", source_mark)
            local: Marks = {}
            values = self.build(source_node, (), local)
            by_key: dict[Any, list[tuple[tuple, tuple[int, int]]]] = {k: [] for k in values}
            for rel, at in local.items():
                if rel:
                    by_key[rel[0]].append((rel, at))
            merged.update(values)
            merged_marks.update(by_key)


def _exact_float(text: str) -> Fraction | float:
    """The exact value of a YAML float literal: a Fraction, or a float for inf/nan."""
    value = text.replace("_", "").lower()
    sign = -1 if value.startswith("-") else 1
    if value.startswith(("-", "+")):
        value = value[1:]
    if value == ".inf":
        return sign * float("inf")
    if value == ".nan":
        return float("nan")
    total = Fraction(0)
    for part in value.split(":"):  # YAML 1.1 base 60: 1:30.5 is 90.5
        match = _DECIMAL.fullmatch(part)
        if match is None or not (match[1] or match[2]):
            raise ValueError(f"invalid float value {text!r}")
        digits, fraction, exponent = match[1], match[2] or "", match[3]
        power = (int(exponent) if exponent else 0)
        if abs(power) > MAX_EXPONENT:
            raise ValueError(f"float value {text!r} is out of range "
                             f"(exponent beyond {MAX_EXPONENT})")
        power -= len(fraction)
        mantissa = int(digits + fraction)
        number = mantissa * 10**power if power >= 0 else Fraction(mantissa, 10**-power)
        total = total * 60 + number
    return sign * total
