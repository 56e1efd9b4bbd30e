"""Sphinx extension: latex -- the PDF's tables and equations fit the page.

Sphinx's LaTeX writer sets a table of more than 30 rows as a longtable of ``l`` columns (no
wrapping: the right-hand columns run off the page) and a shorter one as tabulary (which
squeezes a column of long formulas into a sliver); it sets every formula at its natural width
(sympy's long expressions are wider than the page). For the LaTeX builder only, this extension

* gives every table an explicit column spec (:func:`column_widths`): ragged-right paragraph
  columns whose widths follow the cells' content, a smaller font for wide tables, and a
  longtable (which breaks across pages) wherever LaTeX allows one;
* breaks a long displayed formula at its top-level operators into aligned lines
  (:func:`split_display`), and sets an inline one in pieces cut at those operators
  (:func:`inline_math`), so it wraps as TeX wraps a formula;
* sets every formula (or piece) through a macro that measures it and shrinks it to the line's
  width only when it is still wider (``\\emeInlineMath``, ``\\emeDisplayMath``, defined in
  :data:`PREAMBLE`): a formula that fits is untouched;
* lets inline code break after ``* + = ) _`` too (sympy expressions, calls);
* sets sphinx-exercise's solutions as flowing text under their title (``emeSolution``), not in
  a framed admonition box (:func:`visit_solution`): a frame cannot break inside what it
  nests (a code listing, another frame), so a long solution ran off the page; the PDF prints
  every solution in full, where the site folds it in a dropdown.

The HTML build is not touched. ``tools/check_pdf.py`` checks the result.
"""
from __future__ import annotations

import math
import re

from docutils import nodes
from sphinx import addnodes
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx_exercise.nodes import solution_node

# a line of the PDF's body text, in characters of the body font (A4, 10 pt, sphinx's 1 in
# margins: 452 pt at about 5 pt a character)
LINE_CHARS = 90
# the narrowest column, as a fraction of the line, however little it holds
MIN_FRACTION = 0.08
# an unbreakable piece (a word, a formula) longer than this is not allowed to widen its column
# more: it wraps (code), or is shrunk (a formula)
MAX_TOKEN_CHARS = 40

# \emeInlineMath{tex}: the inline formula as it is when it fits in the line, else shrunk to
# the line's width (a formula that cannot break would run into the margin).
# \emeDisplayMath{tex}: the same for a displayed formula, against the display's width less
# the room of an equation number when it has one (\emeDisplayMath*).
# Tables: \emeP{fraction} is a ragged-right paragraph column of that fraction of the line.
PREAMBLE = r"""
% --- eme121.sphinxext.latex: tables and formulas that fit the page
\usepackage{graphicx}
\usepackage{xurl}
\newsavebox\emeMathBox
\newlength\emeMathRoom
\makeatletter
% a break allowed here that leaves the line before ragged (after a word only: not at the
% start of a paragraph or cell); no space when it is not taken
\newcommand\emeRaggedBreak{\ifhmode\ifdim\lastskip>\z@
  \hskip\z@\@plus 1fil\penalty\z@\hskip\z@\@plus -1fil\relax\fi\fi}
\newcommand\emeInlineMath[1]{%
  \sbox\emeMathBox{$#1$}%
  \ifdim\wd\emeMathBox>\linewidth
    \emeRaggedBreak\resizebox{\linewidth}{!}{\usebox\emeMathBox}%
    \hskip\z@\@plus 1fil\penalty\z@\hskip\z@\@plus -1fil\relax
  \else
    % a long formula that may not break starts a line rather than run into the margin
    \ifdim\wd\emeMathBox>.25\linewidth\emeRaggedBreak\fi
    \(#1\)\fi}
\newcommand\emeDisplayMath{\@ifstar{\eme@display{3em}}{\eme@display{0pt}}}
\newcommand\eme@display[2]{%
  \sbox\emeMathBox{$\displaystyle #2$}%
  \emeMathRoom=\displaywidth
  \ifdim\emeMathRoom>\linewidth \emeMathRoom=\linewidth\fi
  \ifdim\emeMathRoom<1em \emeMathRoom=\linewidth\fi
  \advance\emeMathRoom by -#1\relax
  \ifdim\wd\emeMathBox>\emeMathRoom
    \resizebox{\emeMathRoom}{!}{\usebox\emeMathBox}%
  \else\usebox\emeMathBox\fi}
% a solution (sphinx-exercise): its title as a run-in heading that stays with what follows,
% then the solution as the page's own text, which breaks across pages like any other
\newenvironment{emeSolution}[1]{\par\addvspace{\medskipamount}%
  \noindent{\sphinxstylestrong{#1}}\par\nobreak\smallskip\@afterheading}%
  {\par\addvspace{\medskipamount}}
\makeatother
% the footer: the chapter (even pages) or section (odd) title cut with an ellipsis to the room
% beside the page number, which a long chapter title ran into ("168Chapter 11. Homework ...");
% sphinx's own page style otherwise (sphinxlatexstylepage.sty)
\usepackage{truncate}
\makeatletter
\ifdefined\fancypagestyle
\fancypagestyle{normal}{%
  \fancyhf{}%
  \fancyfoot[RO]{{\py@HeaderFamily\thepage}}%
  \fancyfoot[LO]{{\py@HeaderFamily\truncate{.8\textwidth}{\nouppercase{\rightmark}}}}%
  \fancyhead[RO]{{\py@HeaderFamily \@title\sphinxheadercomma\py@release}}%
  \if@twoside
   \fancyfoot[LE]{{\py@HeaderFamily\thepage}}%
   \fancyfoot[RE]{{\py@HeaderFamily\truncate{.8\textwidth}{\nouppercase{\leftmark}}}}%
   \fancyhead[LE]{{\py@HeaderFamily \@title\sphinxheadercomma\py@release}}%
  \fi
  \renewcommand{\headrulewidth}{0.4pt}%
  \renewcommand{\footrulewidth}{0.4pt}}
\fi
\makeatother
\newcolumntype{\emeP}[1]{>{\raggedright\arraybackslash\hspace{0pt}}%
  p{\dimexpr#1\linewidth-2\tabcolsep\relax}}
% inline code (a sympy expression, a call) also breaks after * + = ) and _, not only after
% . , ; ? ! / as sphinx allows (code blocks keep sphinx's set)
\let\emeSphinxUpquote\sphinxupquote
\protected\def\sphinxupquote#1{{%
  \def\sphinxbreaksafteractivelist{\do\.\do\,\do\;\do\?\do\!\do\/\do\*\do\+\do\=\do\)}%
  \let\emeEscapedUnderscore\_\def\_{\emeEscapedUnderscore\discretionary{}{}{}}%
  \emeSphinxUpquote{#1}}}
% long words, code and numbers wrap rather than run into the margin
\setlength{\emergencystretch}{3em}
\sloppy
% --- end eme121.sphinxext.latex
"""

# containers in which LaTeX cannot break a longtable across pages (boxes, other tables)
_NO_LONGTABLE = (nodes.Admonition, nodes.sidebar, nodes.topic, nodes.table, nodes.footnote)
# ... but for the solutions, which are set as running text (see visit_solution)
_FLOWING = (solution_node,)


def text_width(node: nodes.Node) -> tuple[int, int]:
    """(natural, unbreakable) width of a cell's content in characters of the body font: the
    length of its longest paragraph set on one line, and of its longest piece that cannot be
    broken (a word, or a whole formula)."""
    natural = longest = 0
    for para in _paragraphs(node):
        length = 0
        for piece in para.traverse(lambda n: isinstance(n, (nodes.Text, nodes.math))):
            if isinstance(piece, nodes.math):
                size = math_width(piece.astext())
                length += size
                longest = max(longest, size)
            elif not isinstance(piece.parent, nodes.math):
                text = piece.astext()
                length += len(text)
                longest = max([longest] + [len(w) for w in text.split()])
        natural = max(natural, length)
    return natural, longest


def _paragraphs(node):
    paras = [p for p in node.traverse(nodes.TextElement) if not isinstance(p.parent, nodes.TextElement)]
    return paras or [node]


def math_width(tex: str) -> int:
    """The width of a formula in characters, estimated from its LaTeX: a command is one
    symbol, sub/superscripts count two thirds, braces and spacing nothing; a fraction is as
    wide as its wider part."""
    tex = re.sub(r"\\(left|right|big|Big|bigg|Bigg|displaystyle|mathrm|operatorname|text|mathbf)\b", "", tex)
    tex = re.sub(r"\\[,;:! ]", "", tex)

    def frac(m):
        return "x" * max(math_width(m.group(1)), math_width(m.group(2)))

    for _ in range(4):  # nested fractions, innermost first
        tex = re.sub(r"\\[dt]?frac\{([^{}]*)\}\{([^{}]*)\}", frac, tex)
    scripts = re.findall(r"[_^](\{[^{}]*\}|\\?[A-Za-z0-9])", tex)
    tex = re.sub(r"\\[A-Za-z]+", "x", tex)
    # an operator or relation is set with space either side
    size = len(re.sub(r"[{}\s_^&]", "", tex)) + len(re.findall(r"[-+=<>]", tex))
    return max(1, size - sum(len(s) for s in scripts) // 3)


# a displayed line of math, in symbols as :func:`math_width` counts them
DISPLAY_SYMBOLS = 70


_SPACES = {" ", ",", ";", ":", "!", "quad", "qquad", "enspace", "thinspace"}


def top_level_breaks(tex: str, parens: bool = False) -> list[int]:
    """Where a formula may be broken: before each relation (=) and each binary + or - outside
    braces and \\left...\\right pairs (and outside parentheses and brackets, with ``parens``).
    A sign that starts the formula or follows another operator is unary, not a break."""
    breaks = []
    depth = 0
    last = ""  # the last significant character seen at the top level
    i = 0
    while i < len(tex):
        c = tex[i]
        if c == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", tex[i:])
            word = m.group(1)
            if word == "left":
                depth += 1
            elif word == "right":
                depth -= 1
            i += len(m.group(0))
            if word not in _SPACES:  # a space after a comma leaves a sign unary
                last = "x"
            continue
        if c == "{" or parens and c in "([":
            depth += 1
        elif c == "}" or parens and c in ")]":
            depth -= 1
        elif depth == 0 and c in "+-=" and last not in ("", "+", "-", "=", "(", "[", "^", "_", ",") \
                and not tex[:i].rstrip().endswith("\\not"):
            breaks.append(i)
        if not c.isspace():
            last = c if depth == 0 else "x"
        i += 1
    return breaks


def _balanced(piece: str) -> bool:
    """Braces and \\left/\\right paired, and no backslash left to escape what follows."""
    bare = re.sub(r"\\[{}]", "", piece)
    words = re.findall(r"\\(left|right)\b", piece)
    return (bare.count("{") == bare.count("}") and words.count("left") == words.count("right")
            and not re.search(r"(?<!\\)(\\\\)*\\$", piece))


# \begin{aligned} ... \end{aligned} holding one line with one alignment mark
_ONE_ALIGNED_ROW = re.compile(r"\\begin\{aligned\}((?:(?!\\\\|\\begin|&).)*&(?:(?!\\\\|\\begin|&).)*)"
                              r"\\end\{aligned\}", re.S)


def split_display(tex: str, symbols: int = DISPLAY_SYMBOLS) -> str:
    """A one-line formula wider than ``symbols`` broken at its top-level operators into lines
    of an aligned block (the first line flush, the others indented), as a person would break
    it; a formula that fits, is already in lines (\\\\, &) or has no place to break is returned
    as it is (it is shrunk to the line, if need be, when set)."""
    one_row = _ONE_ALIGNED_ROW.fullmatch(tex.strip())
    if one_row and math_width(tex) > symbols:
        # an aligned block of one line (the errata's printed equations): that line, to break
        tex = one_row.group(1).replace("&", "").strip()
    if "\\\\" in tex or "&" in tex or "\\begin" in tex or math_width(tex) <= symbols:
        return tex
    cuts = top_level_breaks(tex, parens=True)
    if not cuts or not all(_balanced(tex[a:b]) for a, b in zip([0] + cuts, cuts + [len(tex)])):
        return tex
    pieces = [tex[a:b].lstrip() for a, b in zip([0] + cuts, cuts + [len(tex)])]
    lines, current = [], ""
    for piece in pieces:
        first_equals = not lines and piece.startswith("=") and "=" not in current
        if current and math_width(current + piece) > symbols and not first_equals:
            lines.append(current)
            current = piece
        else:
            current = f"{current} {piece}".lstrip()
    lines.append(current)
    if len(lines) == 1:
        return tex
    return "&" + " \\\\\n&\\qquad ".join(lines)


def column_widths(cells: list[list[tuple[int, int]]], line: int = LINE_CHARS) -> list[float]:
    """Fractions of the line for each column of a table whose cells (rows of (natural,
    unbreakable) widths, as :func:`text_width`) are given.

    A table that fits gets its natural widths; else the columns share the line as a browser
    shares it: a column narrower than its share keeps its natural width, the others split
    what is left in proportion to their typical (root mean square) cell, none narrower than its longest unbreakable
    piece (up to MAX_TOKEN_CHARS) or MIN_FRACTION."""
    ncols = max(len(r) for r in cells)
    pad = 2  # the column's separation, in characters
    least = [pad + min(MAX_TOKEN_CHARS, max((r[i][1] for r in cells if i < len(r)), default=0))
             for i in range(ncols)]
    least = [max(m, MIN_FRACTION * line) for m in least]
    natural = [max(least[i], pad + max((r[i][0] for r in cells if i < len(r)), default=0))
               for i in range(ncols)]
    if sum(natural) <= line:
        return [round(n / line, 3) for n in natural]
    widths = [0.0] * ncols
    free = list(range(ncols))
    room = float(line)
    while True:  # fix the columns that need less than an equal share of what is left
        share = room / len(free)
        small = [i for i in free if natural[i] <= share]
        if not small:
            break
        for i in small:
            widths[i] = natural[i]
            room -= natural[i]
            free.remove(i)
        if not free:
            break
    if free:
        # the columns that must wrap share what is left by their typical cell (the root mean
        # square of their cells' widths), not their longest: one long remark in a column of
        # short ones does not take the room of a column of long formulas
        demand = {i: math.sqrt(sum((r[i][0] if i < len(r) else 0) ** 2 for r in cells) / len(cells))
                  for i in free}
        total = sum(demand.values())
        for i in free:
            widths[i] = room * demand[i] / total
        # a column under its least width takes it from the widest of the others
        for i in free:
            lack = least[i] - widths[i]
            if lack > 0:
                donor = max(free, key=lambda j: widths[j] - least[j])
                give = min(lack, max(0.0, widths[donor] - least[donor]))
                widths[donor] -= give
                widths[i] += give
    scale = line / sum(widths)
    return [round(w * scale / line, 3) for w in widths]


def font_size(ncols: int, natural_total: int, line: int = LINE_CHARS) -> str:
    """The font of a table: the body's when it fits, smaller when it is wide or has many columns."""
    if ncols >= 7 or natural_total > 4 * line:
        return r"\footnotesize"
    if ncols >= 4 or natural_total > line:
        return r"\small"
    return ""


class FitTables(SphinxPostTransform):
    """Every table of a LaTeX build gets a column spec of ragged-right paragraph columns sized
    to its content (see the module docstring)."""

    default_priority = 400
    builders = ("latex",)

    def run(self, **kwargs) -> None:
        for table in list(self.document.findall(nodes.table)):
            tgroups = [t for t in table.children if isinstance(t, nodes.tgroup)]
            if len(tgroups) != 1 or table.parent is None:
                continue
            tgroup = tgroups[0]
            rows = list(tgroup.findall(nodes.row))
            if any(e.get("morecols") or e.get("morerows") for r in rows for e in r.children):
                continue  # spanning cells: sphinx sizes those itself
            cells = [[text_width(entry) for entry in row.children] for row in rows]
            if not cells or not any(cells):
                continue
            fractions = column_widths(cells)
            spec = "".join(f"\\emeP{{{f:.3f}}}" for f in fractions)
            parent = table.parent
            parent.insert(parent.index(table), addnodes.tabular_col_spec(spec=spec))
            if not _inside(table, _NO_LONGTABLE) and "longtable" not in table["classes"]:
                table["classes"].append("longtable")
            size = font_size(len(fractions), sum(max(c[0] for c in col) for col in zip(*cells)
                                                 if col))
            if size:
                index = parent.index(table)
                parent.insert(index, nodes.raw("", "\\begingroup" + size + "\n", format="latex"))
                parent.insert(index + 2, nodes.raw("", "\\endgroup\n", format="latex"))


def _inside(node, kinds) -> bool:
    parent = node.parent
    while parent is not None:
        if isinstance(parent, kinds) and not isinstance(parent, _FLOWING):
            return True
        parent = parent.parent
    return False


# a formula that cannot be measured in a box: it labels or tags itself, or is not one formula
_UNBOXABLE = re.compile(r"\\(tag|label|notag|nonumber|intertext)\b"
                        r"|\\begin\{(align|equation|gather|multline|eqnarray|flalign|alignat)\*?\}")


def visit_math(self, node: nodes.Element) -> None:
    tex = node.astext()
    if self.in_title or self.in_caption or _UNBOXABLE.search(tex) or self.table and self.table.has_verbatim:
        self.body.append(r"\protect\(" + tex + r"\protect\)" if self.in_title else r"\(" + tex + r"\)")
    else:
        self.body.append(inline_math(tex))
    raise nodes.SkipNode


def inline_math(tex: str) -> str:
    """An inline formula as pieces cut at its top-level operators, each set by
    \\emeInlineMath (so each is shrunk only if it alone is wider than the line) with TeX's
    own penalty for a break between them: a long formula wraps at its operators, as TeX wraps
    a formula, and only a piece that cannot wrap is shrunk."""
    cuts = [] if re.search(r"\\begin|&|\\\\", tex) else top_level_breaks(tex)
    # keep a piece's trailing whitespace: it may end in a control space ("\\ ")
    pieces = [tex[a:b].lstrip() for a, b in zip([0] + cuts, cuts + [len(tex)])]
    if not all(_balanced(p) for p in pieces):
        pieces = [tex]  # a cut the scan got wrong: the formula whole, as TeX would set it
    out = [r"\emeInlineMath{" + pieces[0] + "}"]
    for piece in pieces[1:]:
        penalty = r"\relpenalty" if piece.startswith("=") else r"\binoppenalty"
        out.append(r"\penalty" + penalty + r"\emeInlineMath{{}" + piece + "}")
    return "".join(out)


def visit_math_block(self, node: nodes.Element) -> None:
    tex = node.astext()
    label = f"equation:{node['docname']}:{node['label']}" if node.get("label") else None
    if node.get("nowrap") or _UNBOXABLE.search(tex) or self.config.math_number_all:
        # an environment of its own (amsmath's align...): as sphinx sets it
        from sphinx.writers.latex import LaTeXTranslator

        return LaTeXTranslator.visit_math_block(self, node)
    parts = [p.strip() for p in tex.split("\n\n") if p.strip()]
    if not parts:
        raise nodes.SkipNode
    body = "\\\\\n".join(split_display(p) for p in parts)
    if label:
        self.body.append(f"\\begin{{equation}}\\label{{{label}}}\n"
                         f"\\emeDisplayMath*{{\\begin{{aligned}}{body}\\end{{aligned}}}}\n\\end{{equation}}\n")
    else:
        self.body.append(f"\\begin{{equation*}}\n"
                         f"\\emeDisplayMath{{\\begin{{aligned}}{body}\\end{{aligned}}}}\n\\end{{equation*}}\n")
    raise nodes.SkipNode


def visit_solution(self, node: nodes.Element) -> None:
    """A solution as ``emeSolution``: the label sphinx-exercise's own visitor sets (a link to
    the solution resolves to it), then its title (the title node's LaTeX is ``{...}``, the
    environment's argument, as for an admonition's title) and its content as running text."""
    docname = self.builder.env.sphinx_exercise_registry[node["label"]]["docname"]
    self.body.append(f"\n\\phantomsection\\label{{{docname}:{node['label']}}}\n\\begin{{emeSolution}}")


def depart_solution(self, node: nodes.Element) -> None:
    self.body.append("\\end{emeSolution}\n")


def add_preamble(app, config) -> None:
    elements = dict(config.latex_elements or {})
    if PREAMBLE not in elements.get("preamble", ""):
        elements["preamble"] = elements.get("preamble", "") + PREAMBLE
    config.latex_elements = elements


def setup(app):
    # sphinx-exercise first, so that its LaTeX visitor of the solution node is the one replaced
    app.setup_extension("sphinx_exercise")
    app.add_node(solution_node, override=True, latex=(visit_solution, depart_solution))
    app.add_post_transform(FitTables)
    app.add_node(nodes.math, override=True, latex=(visit_math, None))
    app.add_node(nodes.math_block, override=True, latex=(visit_math_block, None))
    app.connect("config-inited", add_preamble)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
