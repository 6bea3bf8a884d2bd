"""The XML under every scenario file: a line-remembering parser and the error that names a spot.

The lowest module of the scenario format, so that the readers of its parts (the scenario file,
its surroundings, its mini params) share one parser and one error without importing each other.
Every :class:`ScenarioError` names the file, the element (tag, id and line) and what was
expected.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
import xml.parsers.expat
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

from defix_sumo.errors import UserError
from defix_sumo.io_utils import atomic_write_bytes


class ScenarioError(UserError, ValueError):
    """A scenario file is malformed; the message names file, element and expectation."""

    def __init__(self, path: Path | str, element: str, expected: str) -> None:
        self.path = str(path)
        self.element = element
        self.expected = expected
        super().__init__(f"{path}: {element}: {expected}")


@dataclass(slots=True)
class XmlNode:
    """A parsed XML element that remembers its source line (ElementTree does not)."""

    tag: str
    attrib: dict[str, str]
    line: int
    children: list[XmlNode] = field(default_factory=list)

    def describe(self) -> str:
        """``<vehicle id="x"> (line 12)`` — how errors point at an element."""
        ident = self.attrib.get("id")
        ident_text = f' id="{ident}"' if ident is not None else ""
        return f"<{self.tag}{ident_text}> (line {self.line})"

    def params(self) -> dict[str, str]:
        """The element's ``<param key=... value=...>`` children."""
        return {
            c.attrib.get("key", ""): c.attrib.get("value", "")
            for c in self.children
            if c.tag == "param"
        }

    def to_xml(self, indent: str = "    ") -> str:
        """Serialise back to XML (used to hand non-scenario elements to SUMO unchanged)."""
        attrs = "".join(f" {k}={quoteattr(v)}" for k, v in self.attrib.items())
        if not self.children:
            return f"{indent}<{self.tag}{attrs}/>"
        inner = "\n".join(c.to_xml(indent + "    ") for c in self.children)
        return f"{indent}<{self.tag}{attrs}>\n{inner}\n{indent}</{self.tag}>"


def parse_xml(path: Path) -> XmlNode:
    """Parse ``path`` into an :class:`XmlNode` tree, or raise :class:`ScenarioError`."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ScenarioError(path, "file", f"a readable route file ({exc.strerror})") from exc
    parser = xml.parsers.expat.ParserCreate()
    stack: list[XmlNode] = []
    root: list[XmlNode] = []

    def start(tag: str, attrib: dict[str, str]) -> None:
        node = XmlNode(tag, dict(attrib), parser.CurrentLineNumber)
        if stack:
            stack[-1].children.append(node)
        else:
            root.append(node)
        stack.append(node)

    def end(_tag: str) -> None:
        stack.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        raise ScenarioError(
            path, f"XML (line {exc.lineno}, column {exc.offset})", f"well-formed XML ({exc})"
        ) from exc
    if not root:
        raise ScenarioError(path, "document", "a <routes> root element")
    return root[0]


def write_scenario_file(
    out: Path, root: ET.Element, comment: str, check: Callable[[Path], object] | None = None
) -> Path:
    """Write a scenario file (``<routes>`` tree) atomically: the one writer of the format.

    Mined mini-scenarios and exported situations both go through it, so they read the same:
    the XML declaration, one comment saying where the file came from, the tree indented by
    four spaces. With ``check`` (e.g. :func:`~defix_sumo.sim.scenario_file.load_scenario`
    against the network), the written file is checked before it replaces ``out``; what it
    raises leaves ``out`` as it was.
    """
    ET.indent(root, space="    ")
    body = ET.tostring(root, encoding="unicode")
    safe = comment.replace("--", "- -")  # "--" may not appear inside an XML comment
    text = f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- {safe} -->\n{body}\n'
    atomic_write_bytes(out, text.encode(), check=check)
    return out
