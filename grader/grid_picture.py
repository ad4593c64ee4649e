"""A fill answered as a picture: the problem's grid redrawn with the fill character.

Students often answer a boundary- or flood-fill question by drawing the grid after the
fill instead of listing pixels. `read_grid_picture` recognises such a picture and reads
the filled set from it; it is pure (lines in, pixels out) so that any answer reader can
call it.

>>> grid = ["#####", "#...#", "#.#.#", "#####"]
>>> read_grid_picture(["#####", "#***#", "#*#.#", "#####", ""], grid=grid, fill="*")
([(1, 1), (2, 1), (3, 1), (1, 2)], [])
>>> read_grid_picture(["k,x,y", "0,1,1"], grid=grid, fill="*") is None
True
"""

from __future__ import annotations

from collections.abc import Sequence

#: how many unexpected characters are named one by one before the rest are counted
MAX_NAMED = 5


def _cells(line: str, width: int) -> str | None:
    """The ``width`` pixel characters of one picture line, or None.

    Tried in turn: the line as written, without trailing spaces, without surrounding
    spaces, as characters one space apart (where a pixel may itself be a space), and as
    characters separated by any spaces ("# * * #").

    >>> _cells("# * . #  ", 4), _cells("#*.#", 4), _cells("#*.", 4), _cells("#     #", 4)
    ('#*.#', '#*.#', None, '#  #')
    """
    for candidate in (line, line.rstrip(), line.strip()):
        if len(candidate) == width:
            return candidate
    spaced = line.rstrip()
    if width < len(spaced) <= 2 * width - 1:
        spaced = spaced.ljust(2 * width - 1)
        if not spaced[1::2].strip():
            return spaced[0::2]
    tokens = line.split()
    if len(tokens) == width and all(len(t) == 1 for t in tokens):
        return "".join(tokens)
    return None


def read_grid_picture(lines: Sequence[str], *, grid: Sequence[str], fill: str
                      ) -> tuple[list[tuple[int, int]], list[str]] | None:
    """The filled pixels (x, y) of a picture of ``grid`` after the fill, with warnings;
    None when ``lines`` are not such a picture.

    A picture has the grid's size, one line a row (top row first), and each character
    is either ``fill`` or the grid's own character there. Spaces between characters,
    trailing spaces and blank lines before or after are tolerated. A character that is
    neither is read as not filled, with a warning; when the picture never uses ``fill``
    but puts one other character wherever it changed the grid, that character is read
    as the fill, with a warning. A picture that mostly disagrees with the grid is not a
    picture of it. Pixels that had the fill colour before the fill are not counted.

    >>> grid = ["#..#", "#..#"]
    >>> read_grid_picture(["# X X #", "# X . #"], grid=grid, fill="*")
    ([(1, 0), (2, 0), (1, 1)], ["the picture marks filled pixels with 'X', not '*'; read as '*'"])
    """
    rows = [line.rstrip("\r\n") for line in lines]
    while rows and not rows[-1].strip():
        rows.pop()
    while rows and not rows[0].strip():
        rows.pop(0)
    height = len(grid)
    width = len(grid[0]) if height else 0
    if height == 0 or len(rows) != height:
        return None
    cells = [_cells(line, width) for line in rows]
    if any(c is None for c in cells):
        return None
    picture: list[str] = [c for c in cells if c is not None]
    warnings: list[str] = []
    changed = {picture[y][x] for y in range(height) for x in range(width)
               if picture[y][x] != grid[y][x]}
    if fill not in changed and len(changed) == 1:
        (mark,) = changed
        warnings.append(f"the picture marks filled pixels with {mark!r}, not {fill!r}; "
                        f"read as {fill!r}")
        picture = ["".join(fill if c == mark != o else c for c, o in zip(line, original))
                   for line, original in zip(picture, grid)]
    filled: list[tuple[int, int]] = []
    strange: list[tuple[int, int, str]] = []
    for y in range(height):
        for x in range(width):
            c, original = picture[y][x], grid[y][x]
            if c == fill:
                if original != fill:
                    filled.append((x, y))
            elif c != original:
                strange.append((x, y, c))
    if len(strange) * 2 > width * height:
        return None  # a different picture, or not a picture at all
    for x, y, c in strange[:MAX_NAMED]:
        warnings.append(f"pixel ({x}, {y}) is {c!r}, neither the fill {fill!r} nor the "
                        f"grid's {grid[y][x]!r}; read as not filled")
    if len(strange) > MAX_NAMED:
        warnings.append(f"{len(strange) - MAX_NAMED} more pixels are neither the fill nor "
                        "the grid's own character; read as not filled")
    return filled, warnings
