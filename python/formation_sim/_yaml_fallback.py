"""A small reader of the YAML formation-sim writes (the resolved scenario), for when
python3-yaml is missing: block maps and lists by indentation, flow maps and lists
(`- {name: f1, target: [1, 2]}`), plain or quoted scalars, comments. Not a YAML parser:
anchors, multi-line strings and tags are not read. Scalars as PyYAML reads them: int, float,
true/false, null/~, else the string."""
import re

_INT = re.compile(r"^[-+]?[0-9]+$")
_FLOAT = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$")


def parse_scalar(text):
    text = text.strip()
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "\"'":
        return text[1:-1]
    if _INT.match(text):
        return int(text)
    if _FLOAT.match(text):
        return float(text)
    low = text.lower()
    if low in (".inf", "+.inf"):
        return float("inf")
    if low == "-.inf":
        return float("-inf")
    if low == ".nan":
        return float("nan")
    if low in ("true", "false"):
        return low == "true"
    if low in ("null", "~", ""):
        return None
    return text


def strip_comment(line):
    """The line without its comment: '#' at the start or after whitespace, outside quotes."""
    quote = None
    for i, c in enumerate(line):
        if quote:
            if c == quote:
                quote = None
        elif c in "\"'":
            quote = c
        elif c == "#" and (i == 0 or line[i - 1] in " \t"):
            return line[:i].rstrip()
    return line.rstrip()


def _flow_value(text, i=0):
    """Parses one flow value of `text` from index i: returns (value, next index)."""
    n = len(text)
    while i < n and text[i] in " \t":
        i += 1
    if i < n and text[i] in "[{":
        closing = "]" if text[i] == "[" else "}"
        is_map = text[i] == "{"
        items = {} if is_map else []
        i += 1
        while True:
            while i < n and text[i] in " \t,":
                i += 1
            if i >= n:
                raise ValueError(f"unclosed '{text[i - 1]}' in {text!r}")
            if text[i] == closing:
                return items, i + 1
            if is_map:
                key, i = _flow_scalar(text, i, ":")
                if i >= n or text[i] != ":":
                    raise ValueError(f"expected ':' after {key!r} in {text!r}")
                items[str(key)], i = _flow_value(text, i + 1)
            else:
                value, i = _flow_value(text, i)
                items.append(value)
    return _flow_scalar(text, i, ",]}")


def _flow_scalar(text, i, stops):
    n = len(text)
    while i < n and text[i] in " \t":
        i += 1
    if i < n and text[i] in "\"'":
        end = text.index(text[i], i + 1)
        return text[i + 1:end], end + 1
    j = i
    while j < n and text[j] not in stops:
        j += 1
    return parse_scalar(text[i:j]), j


def _block_value(lines, i, indent):
    """Parses the block node whose lines start at lines[i] with this indent: (value, next i).
    `lines` holds [indent, text] pairs without comments or blank lines."""
    if lines[i][1].startswith("-"):
        items = []
        while i < len(lines) and lines[i][0] == indent and lines[i][1].startswith("-"):
            rest = lines[i][1][1:].lstrip()
            if not rest:
                if i + 1 < len(lines) and lines[i + 1][0] > indent:
                    value, i = _block_value(lines, i + 1, lines[i + 1][0])
                else:
                    value, i = None, i + 1
            elif rest[0] in "[{" or not re.match(r"^[^\s\"'\[{][^:]*:(\s|$)", rest):
                value, i = _flow_value(rest)[0], i + 1
            else:   # "- key: value": a map whose keys are indented like this first key
                key_indent = indent + len(lines[i][1]) - len(rest)
                lines[i] = [key_indent, rest]
                value, i = _block_value(lines, i, key_indent)
            items.append(value)
        return items, i
    out = {}
    while i < len(lines) and lines[i][0] == indent and not lines[i][1].startswith("-"):
        m = re.match(r"^(\"[^\"]*\"|'[^']*'|[^:]+):(?:\s+(.*))?$", lines[i][1])
        if not m:
            raise ValueError(f"expected 'key: value', found {lines[i][1]!r}")
        key = m.group(1).strip().strip("\"'")
        rest = (m.group(2) or "").strip()
        i += 1
        if rest:
            out[key] = _flow_value(rest)[0]
        elif i < len(lines) and (lines[i][0] > indent
                                 or (lines[i][0] == indent and lines[i][1].startswith("-"))):
            out[key], i = _block_value(lines, i, lines[i][0])
        else:
            out[key] = None
    return out, i


def parse_document(text):
    """The document as nested dicts and lists ({} when empty); ValueError when unreadable."""
    lines = []
    for raw in text.splitlines():
        line = strip_comment(raw)
        if line.strip() and line.strip() not in ("---", "..."):
            lines.append([len(line) - len(line.lstrip(" ")), line.strip()])
    if not lines:
        return {}
    try:
        value, end = _block_value(lines, 0, lines[0][0])
    except (IndexError, ValueError) as err:
        raise ValueError(f"cannot read it without python3-yaml ({err})") from err
    if end != len(lines):
        raise ValueError(f"cannot read it without python3-yaml (stopped at line "
                         f"{lines[end][1]!r})")
    return value
