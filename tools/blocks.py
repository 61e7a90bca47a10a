"""Generated blocks in the documentation: a script that measures a table writes it between the
markers `<!-- NAME: begin -->` and `<!-- NAME: end -->` of a Markdown file, so that every figure
in README.md and docs/ comes from the command that regenerates it."""

from pathlib import Path


def write_block(path: Path, name: str, text: str) -> None:
    """Replaces the block `name` of `path` with `text` (a trailing newline is added)."""
    path = Path(path)
    content = path.read_text()
    begin, end = f"<!-- {name}: begin -->\n", f"<!-- {name}: end -->"
    if begin not in content or end not in content:
        raise SystemExit(f"{path}: no block '{name}' (markers {begin.strip()} ... {end})")
    head, rest = content.split(begin, 1)
    _, tail = rest.split(end, 1)
    path.write_text(head + begin + text.rstrip("\n") + "\n" + end + tail)
    print(f"wrote the block '{name}' of {path}")


def write_generated(path: Path, text: str, generator: str, check: bool) -> None:
    """Writes the generated file `path`, or with `check` only compares it with `text` (exit 1 when
    it differs): a hand edit, or a generator changed without running it, fails the check."""
    path = Path(path)
    if check:
        if not path.exists() or path.read_text() != text:
            raise SystemExit(f"{path} is not what {generator} writes: run it")
        print(f"{path} is current")
        return
    path.write_text(text)
    print(f"wrote {path}")
