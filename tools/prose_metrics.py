"""How heavy each page is to read: the measures of issue 19, per page of the book.

    .venv/bin/python tools/prose_metrics.py            # every page in _toc.yml, in order
    .venv/bin/python tools/prose_metrics.py notebooks/05_gimbal_lock.md ...

Columns, each computed from the MyST source of the page:

``words``
    Words of prose: the page with its YAML header, code cells and fenced code, math
    (``$...$``, ``$$...$$``, ``{math}`` blocks), tables, headings, labels, comments, directive
    fences and options, and the bodies of non-prose directives (figures, code, toctree, glossary
    and list-table on the glossary and card pages are kept as prose) removed. A glued number counts
    as one word; ``{cite}`` is dropped; ``{ref}``/``{term}``/``{doc}`` count their link text.
``bold#``
    Glued numbers shown in bold. myst-nb styles every ``span.pasted-text`` bold; while
    ``book/_static/rotbook.css`` does not set it back to normal weight, every inline glue role in
    the prose counts; once it does, only glue roles inside ``**...**`` count.
``checks``
    Check sentences in the prose: a sentence (prose as above, split at ``. ! ?`` followed by a
    space) that reports a test of the text against the code, that is, it matches ``AGREE`` (agree,
    match, differ, error, equal, hold, confirm, check, reproduce, ...) and also ``SAMPLE`` (``at``/
    ``for``/``over``/``of`` + a number + up to two words + random/seeded/sampled/uniformly) or
    ``TOLERANCE`` (``to within``, ``to`` + a glued or written number in e-notation, "to
    rounding", "machine precision"). Sentences inside ``{admonition} Checked`` notes
    (class ``rotbook-checked``) are not prose and are not counted.
``terms``
    ``{term}`` roles anywhere on the page.
``FRE``
    Flesch reading ease of the prose (textstat; higher is easier, 60-70 is plain English, below
    30 is academic). textstat's English syllable counter wants the CMU dictionary, which nltk
    would download; nothing is downloaded here: syllables come from pyphen's bundled en_US
    hyphenation dictionary (textstat's own fallback). "n/a" when textstat is not installed.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# Directives whose body is prose a reader reads.
PROSE_DIRECTIVES = {
    "admonition", "note", "tip", "warning", "important", "caution", "attention", "hint",
    "seealso", "margin", "sidebar", "epigraph", "exercise", "solution", "prf:theorem",
    "prf:proof", "prf:lemma", "prf:definition", "prf:corollary", "prf:remark", "prf:example",
    "prf:proposition", "prf:property", "prf:observation", "glossary", "list-table", "dropdown",
    "topic", "rubric",
}

AGREE = re.compile(
    r"\b(agree|agrees|agreed|agreement|match|matches|matched|differ|differs|difference|error|"
    r"errors|equal|equals|hold|holds|confirm|confirms|confirmed|check|checks|checked|"
    r"reproduce|reproduces|residual|largest|deviat\w*)\b",
    re.I,
)
SAMPLE = re.compile(
    r"\b(at|for|over|of|on)\s+(NUM|\d[\d,]*)\s+(\w+\s+){0,2}?"
    r"(random|seeded|sampled|uniformly|test)\b",
    re.I,
)
TOLERANCE = re.compile(
    r"\bto\s+(within\s+)?(NUM\b|\d(\.\d+)?e-?\d+)|\bto rounding\b|\bmachine precision\b|"
    r"\bwithin rounding\b",
    re.I,
)

GLUE_ROLE = re.compile(r"\{glue(:text|:md|:any)?\}`[^`]*`")
ROLE = re.compile(r"\{([\w:-]+)\}`([^`]*)`")
DIRECTIVE_OPEN = re.compile(r"^(\s*)(`{3,}|:{3,})\{([\w:-]+)\}(.*)$")
FENCE_OPEN = re.compile(r"^(\s*)(`{3,}|~{3,})")


@dataclass
class Page:
    path: Path
    prose: str  # the prose as plain text, one paragraph per line, roles resolved
    marked: str  # the prose with roles kept (for bold and term counts inside the prose)
    raw: str


def _role_text(match: re.Match) -> str:
    name, body = match.group(1), match.group(2)
    if name.startswith("glue"):
        return "NUM"
    if name in {"cite", "cite:p", "cite:t", "footcite"}:
        return ""
    if name in {"eq"}:
        return "(1)"
    if name in {"numref", "prf:ref", "ref", "doc", "term", "download", "abbr"}:
        text = re.sub(r"\s*<[^>]*>$", "", body)
        return "Fig. 1" if name == "numref" and not text.strip() else text
    return body


def prose_blocks(text: str, keep_checked: bool = False) -> list[tuple[str, str]]:
    """Split a MyST page into prose lines, each with the name of its innermost directive.

    Returns ``(line, context)`` pairs; context is "" for top-level prose, or the directive name
    with its title (``"admonition Checked"``) and class, so callers can drop or keep them.
    """
    lines = text.splitlines()
    if lines and lines[0].strip() == "---":
        end = next((i for i in range(1, len(lines)) if lines[i].strip() == "---"), 0)
        lines = lines[end + 1:]
    out: list[tuple[str, str]] = []
    stack: list[tuple[str, str, bool]] = []  # (closing fence, context, is prose)
    in_options = False
    in_dollar = False
    gated = ""  # "solution" between a gated {solution-start} and its {solution-end}
    for line in lines:
        stripped = line.strip()
        if stack and stripped == stack[-1][0]:
            stack.pop()
            in_options = False
            continue
        if in_dollar:
            if re.search(r"\$\$(\s*\([\w:-]+\))?$", stripped):
                in_dollar = False
            continue
        if stack and not stack[-1][2]:
            # Non-prose blocks (code, math, figures) are skipped whole.
            continue
        m = DIRECTIVE_OPEN.match(line)
        if m:
            fence, name, arg = m.group(2), m.group(3), m.group(4).strip()
            if name in ("solution-start", "solution-end"):
                gated = "solution" if name == "solution-start" else ""
            context = f"{name} {arg}".strip()
            stack.append((fence, context, name in PROSE_DIRECTIVES))
            in_options = True
            continue
        m = FENCE_OPEN.match(line)
        if m:
            stack.append((m.group(2), "code", False))
            continue
        if in_options:
            if stripped.startswith(":") and not stripped.startswith(":::"):
                if stack and stripped.startswith(":class:"):
                    fence, context, prose = stack[-1]
                    stack[-1] = (fence, f"{context} [{stripped[7:].strip()}]", prose)
                continue
            in_options = False
        if stripped.startswith("$$"):
            if not (len(stripped) > 2 and re.search(r".\$\$(\s*\([\w:-]+\))?$", stripped)):
                in_dollar = True
            continue
        if (not stripped or stripped.startswith("#") or stripped.startswith("|")
                or re.fullmatch(r"\([\w:-]+\)=", stripped) or stripped.startswith("<!--")
                or stripped.startswith("+++")):
            out.append(("", ""))
            continue
        context = " / ".join([gated] * bool(gated) + [c for _, c, _ in stack])
        if not keep_checked and "rotbook-checked" in context:
            continue
        out.append((stripped, context))
    return out


def paragraphs(text: str, keep_checked: bool = False, skip=lambda context: False) -> list[str]:
    """Prose paragraphs with roles kept, math removed, joined across line breaks."""
    paras: list[str] = []
    current: list[str] = []
    last_context = None
    for line, context in prose_blocks(text, keep_checked):
        if skip(context):
            line = ""
        if not line or context != last_context:
            if current:
                paras.append(" ".join(current))
            current = []
        if line:
            current.append(line)
        last_context = context
    if current:
        paras.append(" ".join(current))
    return [strip_math(p) for p in paras]


def strip_math(text: str) -> str:
    text = re.sub(r"\$\$.*?\$\$", " ", text)
    text = re.sub(r"(?<!\\)\$[^$]+\$", " ", text)
    return text


def plain(paragraph: str) -> str:
    """A paragraph as plain words: roles resolved, code and markup removed."""
    text = ROLE.sub(_role_text, paragraph)
    text = re.sub(r"`[^`]*`", "x", text)
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)(\{[^}]*\})?", r"\1", text)
    text = re.sub(r"\*\*|__|(?<!\w)[*_](?!\s)|(?<!\s)[*_](?!\w)", "", text)
    text = re.sub(r"\s+", " ", text)
    return text.strip()


def sentences(text: str) -> list[str]:
    return [s for s in re.split(r"(?<=[.!?])\s+(?=[A-Z0-9\"'(\[])", text) if s.strip()]


def words(text: str) -> list[str]:
    return re.findall(r"[A-Za-z0-9][\w'’.-]*", text)


def css_unbolds_glue() -> bool:
    css = (ROOT / "book" / "_static" / "rotbook.css").read_text()
    return bool(re.search(r"span\.pasted-text[^{]*\{[^}]*font-weight:\s*(normal|400|inherit)", css))


def bold_numbers(paragraphs_marked: list[str], css_override: bool | None = None) -> int:
    if css_override is None:
        css_override = css_unbolds_glue()
    text = "\n".join(paragraphs_marked)
    if not css_override:
        return len(GLUE_ROLE.findall(text))
    return sum(len(GLUE_ROLE.findall(b)) for b in re.findall(r"\*\*(.+?)\*\*", text))


def is_check_sentence(sentence: str) -> bool:
    if not AGREE.search(sentence):
        return False
    return bool(SAMPLE.search(sentence) or TOLERANCE.search(sentence))


# ---- glossary terms at first use (tests/test_reader_path.py) ----

# Surface forms for terms whose plain word is also used in other senses or has other forms; any
# other term matches itself, with an optional plural, case-insensitively, dashes and
# apostrophes either way.
TERM_FORMS = {
    # "sequence" of Euler angles: "Euler sequence", or "sequence" followed by its code string
    "sequence": r"Euler\s+sequences?|sequences?(?=\s+`)",
    # "inverse" as a noun: "the inverse", "its inverse", ...
    "inverse": r"(the|its|an|their|whose)\s+inverses?(?!\s+(square|map|function|problem))",
    "rotation matrix": r"rotation\s+matri(x|ces)",
    "world and object axes": r"world\s+and\s+object\s+axes|world\s+axes|object\s+axes",
    "Euler angles": r"Euler\s+angles?",
    "angular velocity": r"angular\s+velocit(y|ies)",
    "homogeneous coordinates": r"homogeneous\s+coordinates?",
    "yaw, pitch and roll": r"yaw,\s+pitch\s+and\s+roll",
    "active/passive": r"active/passive",
    "MRP": r"MRPs?|modified\s+Rodrigues\s+parameters?",
    "Lie algebra so(3)": r"Lie\s+algebra(\s+so\(3\))?",
    "singularity": r"singularit(y|ies)",
    "composition": r"compositions?(?!\s+of\s+(the\s+)?(a|an|the)?\s*(mesh|scene|models?))",
}


def glossary_terms() -> list[str]:
    """The terms of ``book/glossary.md``, longest first."""
    text = (ROOT / "book" / "glossary.md").read_text()
    block = re.search(r"```\{glossary\}\n(.*?)\n```", text, re.S).group(1)
    terms = [line.strip() for line in block.splitlines() if line and not line[0].isspace()]
    return sorted(terms, key=len, reverse=True)


def term_pattern(term: str) -> re.Pattern:
    if term in TERM_FORMS:
        body = TERM_FORMS[term]
    else:
        body = re.escape(term)
        body = re.sub(r"\\?[–-]", "[–-]", body)
        body = re.sub(r"\\?['’]", "['’]", body)
        body = body.replace(r"\ ", r"\s+")
        if re.search(r"[A-Za-z]$", term):
            body += "(s|es)?"
    return re.compile(rf"(?<![\w-])({body})(?![\w-])", re.I)


def first_use_problems(text: str, terms: list[str] | None = None) -> list[str]:
    """Glossary terms whose first use in the page's prose is not a ``{term}`` link.

    Prose as for the word count, without headings and without ``{solution}`` bodies. Text inside
    other roles (``{ref}``, ``{cite}``, ``{glue}``, ...), inline code, math and link text is not
    a use. A ``{term}`` role is a linked use of its target; where a longer term matches, the
    shorter terms inside it (the "quaternion" of "unit quaternion") are not a use.
    """
    terms = terms if terms is not None else glossary_terms()
    problems = []
    paras = paragraphs(text, skip=lambda context: "solution" in context)
    prose = "\n".join(paras)
    linked: dict[str, int] = {}
    masked = list(prose)

    def mask(a: int, b: int) -> None:
        masked[a:b] = " " * (b - a)

    for m in ROLE.finditer(prose):
        if m.group(1) == "term":
            target = re.sub(r"^.*<([^>]*)>$", r"\1", m.group(2)).strip().lower()
            linked.setdefault(target, m.start())
        mask(m.start(), m.end())
    for m in re.finditer(r"\[[^\]]*\]\([^)]*\)", prose):
        mask(m.start(), m.end())
    for m in re.finditer(r"`[^`]*`", prose):  # code stays visible as a run of backticks
        masked[m.start():m.end()] = "`" * (m.end() - m.start())
    masked_text = "".join(masked)
    bare: dict[str, int] = {}
    for term in terms:
        for m in term_pattern(term).finditer(masked_text):
            bare.setdefault(term.lower(), m.start())
            # inner words of a longer term are not uses of a shorter one
            a, b = m.start(), m.end()
            masked_text = masked_text[:a] + " " * (b - a) + masked_text[b:]
    for term in terms:
        key = term.lower()
        if key in bare and (key not in linked or linked[key] > bare[key]):
            start = bare[key]
            context = prose[max(0, start - 40):start + 40].replace("\n", " ")
            problems.append(f"{term!r} first used unlinked: ...{context}...")
    return problems


def flesch(text: str) -> str:
    try:
        import textstat
        from textstat.backend.counts import _count_syllables
    except ImportError:
        return "n/a"
    # Syllables from pyphen's bundled dictionary: textstat's CMU path would download data.
    _count_syllables.get_cmudict = lambda lang: None
    return f"{textstat.flesch_reading_ease(text):.0f}"


def measure(path: Path) -> dict[str, str | int]:
    raw = path.read_text()
    marked = paragraphs(raw)
    plains = [plain(p) for p in marked]
    prose = "\n".join(plains)
    checks = sum(is_check_sentence(s) for p in plains for s in sentences(p))
    return {
        "page": str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path),
        "words": len(words(prose)),
        "bold#": bold_numbers(marked),
        "checks": checks,
        "terms": len(re.findall(r"\{term\}`", raw)),
        "FRE": flesch(" ".join(plains)),
    }


def toc_pages() -> list[Path]:
    toc = (ROOT / "_toc.yml").read_text()
    files = [*re.findall(r"^root:\s*(\S+)", toc, re.M), *re.findall(r"file:\s*(\S+)", toc)]
    pages = []
    for f in files:
        for suffix in (".md", ".ipynb"):
            if (ROOT / (f + suffix)).exists():
                pages.append(ROOT / (f + suffix))
                break
    return pages


def main(argv: list[str]) -> None:
    paths = [Path(a).resolve() for a in argv] or toc_pages()
    rows = [measure(p) for p in paths]
    cols = ["page", "words", "bold#", "checks", "terms", "FRE"]
    width = max(len(str(r["page"])) for r in rows)
    print(f"{'page':{width}s} " + " ".join(f"{c:>7s}" for c in cols[1:]))
    for r in rows:
        print(f"{r['page']!s:{width}s} " + " ".join(f"{r[c]!s:>7s}" for c in cols[1:]))
    total = {c: sum(int(r[c]) for r in rows) for c in ("words", "bold#", "checks", "terms")}
    print(f"{'total':{width}s} " + " ".join(f"{total[c]:>7d}" for c in cols[1:5]))
    print("(bold# counts every inline glue role: rotbook.css leaves myst-nb's bold)"
          if not css_unbolds_glue() else
          "(bold# counts glue roles inside **...**: rotbook.css sets pasted text to normal weight)")


if __name__ == "__main__":
    main(sys.argv[1:])
