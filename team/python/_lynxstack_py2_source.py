"""--compat 2020, the source: a team's Python 2.7 module as Python 3 code
that runs with Python 2's semantics (docs/TEAM_SCRIPTS.md, "--compat 2020").

Three passes, each doing what a well-kept tool does best:
1. Tabs in indentation become spaces to the next multiple of 8 columns, as
   Python 2's tokenizer counted them (Python 3 raises TabError where the
   mix is ambiguous). Only the indentation of lines that hold a token: a
   tab inside a string, or a multi-line string's lines, is left alone.
2. lib2to3 (Debian's python3-lib2to3) rewrites the syntax and the library
   calls: print, exec, backticks, <>, except E, e, octal and long literals,
   ur'', has_key, xrange, iteritems, map/filter/zip/keys() as lists, the
   renamed modules, implicit relative imports (only in a package, as
   Python 2 had them). fix_future is left out: the AST pass must still see
   `from __future__ import division`.
3. An AST pass gives `/` Python 2's meaning (the runtime's div: floor
   between integers, numpy's included) unless the module imports
   division from __future__, and binds round, cmp and file to Python 2's
   (_lynxstack_py2_runtime) as module globals, so a name the module
   defines itself still wins.
Line numbers are the file's own in every pass, so tracebacks point at it.
"""

import ast
import io
import tokenize
import warnings

with warnings.catch_warnings():  # lib2to3 says it is deprecated, on import
    warnings.simplefilter("ignore")
    from lib2to3 import refactor
    from lib2to3.pgen2 import parse as _parse
    from lib2to3.pgen2 import tokenize as _py2_tokenize

RUNTIME = "_lynxstack_py2_runtime"
DIV, IDIV = "__lynxstack_div__", "__lynxstack_idiv__"
# Python 2 builtins that Python 3 changed or dropped, bound by the runtime
# (reduce, intern and reload rather than by lib2to3's fixers, which add an
# import line at the top and so move every line after it).
GLOBALS = ("round", "cmp", "file", "reduce", "intern", "reload")

_FIXERS = [f for f in refactor.get_fixers_from_package("lib2to3.fixes")
           if f.rsplit(".", 1)[1] not in ("fix_future", "fix_reduce", "fix_intern", "fix_reload")]
_tools = {}


def _tool(in_package):
    """One RefactoringTool per kind (building one loads the grammar)."""
    if in_package not in _tools:
        fixers = _FIXERS if in_package else [f for f in _FIXERS if not f.endswith(".fix_import")]
        _tools[in_package] = refactor.RefactoringTool(fixers)
    return _tools[in_package]


def decode(data, path):
    """The file's text: its coding cookie's encoding, else UTF-8 (Python 2
    assumed ASCII and refused other bytes; latin-1 is taken where UTF-8
    fails rather than refuse)."""
    try:
        encoding, _ = tokenize.detect_encoding(io.BytesIO(data).readline)
    except SyntaxError:
        encoding = "utf-8"
    try:
        text = data.decode(encoding)
    except (UnicodeDecodeError, LookupError):
        text = data.decode("latin-1")
    return text.lstrip("\ufeff")


def expand_tabs(text, path):
    """Indentation with tabs as Python 2 read it: each tab to the next
    multiple of 8 columns. Raises IndentationError where Python 2 did."""
    lines = text.splitlines(keepends=True)
    starts = set()  # the rows on which a token starts
    inside = set()  # the rows a multi-line string continues on: their tabs are its own
    try:
        for tok in _py2_tokenize.generate_tokens(io.StringIO(text).readline):
            starts.add(tok[2][0])
            inside.update(range(tok[2][0] + 1, tok[3][0] + 1))
    except IndentationError as e:
        raise IndentationError(e.msg, (path,) + tuple(e.args[1][1:])) from None
    except _py2_tokenize.TokenError:
        pass  # an unfinished statement: lib2to3 says so, with its line
    for row in starts - inside:
        i = row - 1
        if i >= len(lines) or "\t" not in lines[i]:
            continue
        line = lines[i]
        body = line.lstrip(" \t\f")
        indent = line[:len(line) - len(body)]
        column = 0
        for ch in indent:
            column = (column // 8 + 1) * 8 if ch == "\t" else (0 if ch == "\f" else column + 1)
        lines[i] = " " * column + body
    return "".join(lines)


def to_python3(text, path, in_package):
    """lib2to3's rewrite; a Python 2 syntax error as a SyntaxError at its line."""
    if not text.endswith("\n"):
        text += "\n"
    try:
        return str(_tool(in_package).refactor_string(text, path))
    except _parse.ParseError as e:
        lineno, column = e.context[1]
        lines = text.splitlines()
        line = lines[lineno - 1] if 0 < lineno <= len(lines) else ""
        raise SyntaxError("invalid syntax (as Python 2.7)", (path, lineno, column + 1, line)) \
            from None
    except _py2_tokenize.TokenError as e:
        raise SyntaxError(e.args[0] + " (as Python 2.7)", (path, e.args[1][0], 1, "")) from None


def _slice_value(node):
    """A subscript's index as an expression: a[1:3] indexes with slice(1, 3)."""
    if isinstance(node, ast.Slice):
        none = ast.Constant(None)
        return ast.Call(ast.Name("slice", ast.Load()),
                        [node.lower or none, node.upper or none, node.step or none], [])
    if isinstance(node, ast.Tuple):
        return ast.Tuple([_slice_value(e) for e in node.elts], ast.Load())
    return node


class _Py2Semantics(ast.NodeTransformer):
    """`a / b` -> div(a, b); `t /= v` -> t = idiv(t, v), evaluating t's
    object and index once, as the augmented assignment did."""

    def __init__(self):
        self.temps = 0
        self.used = []  # the temporaries of the statement being rewritten

    def visit_BinOp(self, node):
        self.generic_visit(node)
        if not isinstance(node.op, ast.Div):
            return node
        return ast.copy_location(
            ast.Call(ast.Name(DIV, ast.Load()), [node.left, node.right], []), node)

    def _temp(self, value, node):
        self.temps += 1
        name = "_lynxstack_t%d" % self.temps
        self.used.append(name)
        return name, ast.copy_location(ast.Assign([ast.Name(name, ast.Store())], value), node)

    def visit_AugAssign(self, node):
        self.generic_visit(node)
        if not isinstance(node.op, ast.Div):
            return node
        target, before = node.target, []
        if isinstance(target, ast.Attribute):
            obj, assign = self._temp(target.value, node)
            before.append(assign)
            load = ast.Attribute(ast.Name(obj, ast.Load()), target.attr, ast.Load())
            store = ast.Attribute(ast.Name(obj, ast.Load()), target.attr, ast.Store())
        elif isinstance(target, ast.Subscript):
            obj, assign_obj = self._temp(target.value, node)
            key, assign_key = self._temp(_slice_value(target.slice), node)
            before += [assign_obj, assign_key]
            load = ast.Subscript(ast.Name(obj, ast.Load()), ast.Name(key, ast.Load()), ast.Load())
            store = ast.Subscript(ast.Name(obj, ast.Load()), ast.Name(key, ast.Load()),
                                  ast.Store())
        else:  # a name
            load, store = ast.Name(target.id, ast.Load()), ast.Name(target.id, ast.Store())
        call = ast.Call(ast.Name(IDIV, ast.Load()), [load, node.value], [])
        after = [ast.copy_location(ast.Delete([ast.Name(n, ast.Del()) for n in self.used]), node)
                 ] if self.used else []  # not left behind, in a class body as attributes
        self.used = []
        return before + [ast.copy_location(ast.Assign([store], call), node)] + after


def _future_division(tree):
    return any(isinstance(s, ast.ImportFrom) and s.module == "__future__" and
               any(a.name == "division" for a in s.names) for s in tree.body)


def _runtime_import(tree):
    """`from _lynxstack_py2_runtime import round, cmp, file, div, idiv`,
    after the docstring and the __future__ imports (which must come first)."""
    at = 0
    body = tree.body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
            and isinstance(body[0].value.value, str):
        at = 1
    while at < len(body) and isinstance(body[at], ast.ImportFrom) and \
            body[at].module == "__future__":
        at += 1
    names = [ast.alias(n, None) for n in GLOBALS + (DIV, IDIV)]
    node = ast.ImportFrom(RUNTIME, names, 0)
    line = body[at].lineno if at < len(body) else 1
    node.lineno, node.col_offset, node.end_lineno, node.end_col_offset = line, 0, line, 0
    body.insert(at, node)


def translate(data, path, in_package):
    """The Python 3 AST of a Python 2 module's bytes (see the module's doc)."""
    text = to_python3(expand_tabs(decode(data, path), path), path, in_package)
    tree = ast.parse(text, path)
    if not _future_division(tree):
        tree = _Py2Semantics().visit(tree)
    _runtime_import(tree)
    return ast.fix_missing_locations(tree)


def compile_py2(data, path, in_package=False):
    """A code object for the module in `data` (bytes), read as Python 2.7."""
    return compile(translate(data, path, in_package), path, "exec", dont_inherit=True)
