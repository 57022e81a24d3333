#!/usr/bin/python3
"""Independent reference implementation of fuzzynav's fuzzy inference.

Written from the semantics (DESIGN.md, the public headers' comments) without
reading or calling the C++ engine, so that its numbers can serve as golden
values for the C++ code and the `fuzzy` CLI.

    reference.py RULES.json INPUTS.csv          # prints CSV: inputs then outputs
    reference.py RULES.json INPUTS.csv --verify  # also checks every integral
                                                 # defuzzification against a
                                                 # brute-force 1e6-point one

INPUTS.csv has a header of input names (any order) and one sample per row;
the output has the inputs (as read) in the order of the rulebase, then the outputs,
each value printed with 17 significant digits ("nan" for NaN).

Semantics mirrored:
- an input with lock_range is clamped to its range; NaN stays NaN;
- term membership = shape(x) * height; hedges apply right to left;
- rule strength = weight * antecedent (and = block t-norm, or = block
  s-norm); a rule mentioning a NaN input has strength 0; a rule fires when
  its strength > 0 (activation "general": every fired rule is activated);
- Mamdani/Larsen: activated term = implication(strength, term(x)),
  aggregated with the output's s-norm; centroid / bisector over the output
  range, computed EXACTLY in rational arithmetic (fractions.Fraction) from
  the breakpoints of the piecewise-linear aggregated set: every term vertex,
  every crossing of a term with its clipping level and every crossing of two
  activated terms (or of their bounded sum with 1) splits the range, and on
  each piece the aggregated set is linear and integrated in closed form;
- weighted average / weighted sum: each fired rule counts on its own when
  the output's aggregation is null, otherwise the activations of one term
  are first combined with that s-norm; z = the constant, the linear
  function c . inputs + k (Takagi-Sugeno), or the x in [min, max] where the
  monotonic term equals w, clamped to the range (Tsukamoto);
- no rule fired (or an empty aggregated set) -> the output's default (NaN
  when null); an output with lock_range is clamped to its range.
"""

import argparse
import csv
import json
import math
import re
import sys
from fractions import Fraction

NAN = float("nan")


class ReferenceError(Exception):
    """A rulebase feature this reference does not implement."""


# --------------------------------------------------------------------------
# Shapes. `membership` works in floats for every shape; `pl_membership`
# evaluates the piecewise-linear shapes with Python numbers of any kind
# (Fractions included) so that the exact integration can use it.


def pl_membership(shape, p, x):
    """Piecewise-linear shapes, generic in the number type (no height)."""
    if shape == "triangle":
        a, b, c = p
        if x < a or x > c:
            return 0 * x
        if x == b:
            return 1 + 0 * x
        if x < b:
            return (x - a) / (b - a)
        return (c - x) / (c - b)
    if shape == "trapezoid":
        a, b, c, d = p
        if x < a or x > d:
            return 0 * x
        if x < b:
            return (x - a) / (b - a)
        if x <= c:
            return 1 + 0 * x
        if x < d:
            return (d - x) / (d - c)
        return 0 * x  # x == d with c < d
    if shape == "rectangle":
        s, e = p
        return 1 + 0 * x if s <= x <= e else 0 * x
    if shape == "ramp":
        s, e = p
        if s == e:
            return 0 * x
        if s < e:
            if x <= s:
                return 0 * x
            if x >= e:
                return 1 + 0 * x
            return (x - s) / (e - s)
        if x >= s:
            return 0 * x
        if x <= e:
            return 1 + 0 * x
        return (s - x) / (s - e)
    if shape == "discrete":
        xs, ys = p[0::2], p[1::2]
        if x <= xs[0]:
            return ys[0] + 0 * x
        if x >= xs[-1]:
            return ys[-1] + 0 * x
        for i in range(len(xs) - 1):
            if xs[i] <= x <= xs[i + 1]:
                if xs[i + 1] == xs[i]:
                    return ys[i + 1] + 0 * x
                return ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i])
    raise ReferenceError(f"{shape} is not piecewise linear")


PIECEWISE_LINEAR = {"triangle", "trapezoid", "rectangle", "ramp", "discrete"}
MONOTONIC = {"ramp", "sigmoid", "s-shape", "z-shape", "concave"}
TAKAGI_SUGENO = {"constant", "linear"}


def pl_breakpoints(shape, p):
    """The x where a piecewise-linear shape may change slope (or jump)."""
    if shape == "discrete":
        return list(p[0::2])
    return list(p)


def s_shape(x, s, e):
    if x <= s:
        return 0.0
    if x <= (s + e) / 2:
        return 2 * ((x - s) / (e - s)) ** 2
    if x < e:
        return 1 - 2 * ((x - e) / (e - s)) ** 2
    return 1.0


def sigmoid(x, inflection, slope):
    t = -slope * (x - inflection)
    if t > 700:  # exp overflow: the limit
        return 0.0
    return 1.0 / (1.0 + math.exp(t))


def shape_value(shape, p, x):
    """Float membership of x in a shape with height 1 (fuzzylite formulas)."""
    if shape in PIECEWISE_LINEAR:
        return float(pl_membership(shape, p, x))
    if shape == "gaussian":
        m, sd = p
        return math.exp(-((x - m) ** 2) / (2 * sd * sd))
    if shape == "gaussian-product":
        ma, sa, mb, sb = p
        a = math.exp(-((x - ma) ** 2) / (2 * sa * sa)) if x < ma else 1.0
        b = math.exp(-((x - mb) ** 2) / (2 * sb * sb)) if x > mb else 1.0
        return a * b
    if shape == "bell":
        c, w, s = p
        return 1.0 / (1.0 + abs((x - c) / w) ** (2 * s))
    if shape == "sigmoid":
        return sigmoid(x, p[0], p[1])
    if shape == "sigmoid-difference":
        left, rising, falling, right = p
        return abs(sigmoid(x, left, rising) - sigmoid(x, right, falling))
    if shape == "sigmoid-product":
        left, rising, falling, right = p
        return sigmoid(x, left, rising) * sigmoid(x, right, falling)
    if shape == "s-shape":
        return s_shape(x, p[0], p[1])
    if shape == "z-shape":
        return 1.0 - s_shape(x, p[0], p[1])
    if shape == "concave":
        i, e = p
        if i <= e:  # increasing
            return (e - i) / (2 * e - i - x) if x < e else 1.0
        return (i - e) / (i - 2 * e + x) if x > e else 1.0
    if shape == "spike":
        c, w = p
        return math.exp(-abs(10.0 / w * (x - c)))
    if shape == "cosine":
        c, w = p
        if x < c - w / 2 or x > c + w / 2:
            return 0.0
        return 0.5 * (1 + math.cos(2.0 / w * math.pi * (x - c)))
    raise ReferenceError(f"shape {shape} is not implemented by the reference")


class Term:
    def __init__(self, spec):
        self.name = spec["name"]
        self.shape = spec["shape"]
        self.params = [float(v) for v in spec["params"]]
        self.height = float(spec.get("height", 1.0))

    def membership(self, x):
        if math.isnan(x):
            return NAN
        return self.height * shape_value(self.shape, self.params, x)

    def takagi_sugeno_value(self, inputs):
        if self.shape == "constant":
            return self.params[0]
        if self.shape == "linear":
            return sum(c * v for c, v in zip(self.params[:-1], inputs)) + self.params[-1]
        raise ReferenceError(f"{self.name}: {self.shape} is not a Takagi-Sugeno term")

    def tsukamoto(self, w, lo, hi):
        """The x in [lo, hi] where the (height 1) monotonic term equals w."""
        if self.height != 1.0:
            raise ReferenceError(f"{self.name}: Tsukamoto with height != 1")
        shape, p = self.shape, self.params
        if shape == "ramp":
            s, e = p
            z = s + w * (e - s)
        elif shape in ("s-shape", "z-shape"):
            s, e = p
            u = w if shape == "s-shape" else 1.0 - w  # the s-shape level to reach
            if u <= 0.5:
                z = s + (e - s) * math.sqrt(u / 2)
            else:
                z = e - (e - s) * math.sqrt((1 - u) / 2)
        elif shape == "sigmoid":
            inflection, slope = p
            if w >= 1.0:
                z = math.inf if slope > 0 else -math.inf
            else:
                z = inflection - math.log(1.0 / w - 1.0) / slope
        elif shape == "concave":
            i, e = p
            z = 2 * e - i + (i - e) / w
        else:
            raise ReferenceError(f"{self.name}: {shape} is not monotonic")
        return min(max(z, lo), hi)


# --------------------------------------------------------------------------
# Operators.

TNORMS = {
    "minimum": min,
    "algebraic-product": lambda a, b: a * b,
    "bounded-difference": lambda a, b: max(0.0, a + b - 1),
    "drastic-product": lambda a, b: min(a, b) if max(a, b) == 1 else 0.0,
    "einstein-product": lambda a, b: a * b / (2 - (a + b - a * b)),
    "hamacher-product": lambda a, b: 0.0 if a + b == 0 else a * b / (a + b - a * b),
    "nilpotent-minimum": lambda a, b: min(a, b) if a + b > 1 else 0.0,
}
SNORMS = {
    "maximum": max,
    "algebraic-sum": lambda a, b: a + b - a * b,
    "bounded-sum": lambda a, b: min(1.0, a + b),
    "drastic-sum": lambda a, b: max(a, b) if min(a, b) == 0 else 1.0,
    "einstein-sum": lambda a, b: (a + b) / (1 + a * b),
    "hamacher-sum": lambda a, b: 1.0 if a * b == 1 else (a + b - 2 * a * b) / (1 - a * b),
    "nilpotent-maximum": lambda a, b: max(a, b) if a + b < 1 else 1.0,
    "normalized-sum": lambda a, b: (a + b) / max(1.0, max(a, b)),
    "unbounded-sum": lambda a, b: a + b,
}
HEDGES = {
    "not": lambda x: 1 - x,
    "very": lambda x: x * x,
    "somewhat": math.sqrt,
    "extremely": lambda x: 2 * x * x if x <= 0.5 else 1 - 2 * (1 - x) * (1 - x),
    "seldom": lambda x: math.sqrt(x / 2) if x <= 0.5 else 1 - math.sqrt((1 - x) / 2),
}


# --------------------------------------------------------------------------
# The rule language (recursive descent; `and` binds tighter than `or`).

TOKEN = re.compile(r"\s*(?:(\()|(\))|([A-Za-z_][A-Za-z0-9_.]*)|([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?))")
KEYWORDS = {"if", "then", "is", "and", "or", "with"}


def tokenize(text):
    tokens, pos = [], 0
    text = text.rstrip()
    while pos < len(text):
        m = TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ReferenceError(f"cannot tokenize rule {text!r} at {pos}")
        tokens.append(m.group(m.lastindex))
        pos = m.end()
    return tokens


class Rule:
    """antecedent: ("is", var, hedges, term) | ("and"|"or", left, right)."""

    def __init__(self, text, weight=1.0):
        self.text = text
        self.tokens = tokenize(text)
        self.i = 0
        self.expect("if")
        self.antecedent = self.expression()
        self.expect("then")
        self.consequents = [self.proposition()]
        while self.peek() == "and":
            self.i += 1
            self.consequents.append(self.proposition())
        self.weight = weight
        if self.peek() == "with":
            self.i += 1
            self.weight = weight * float(self.next())
        if self.peek() is not None:
            raise ReferenceError(f"trailing {self.peek()!r} in rule {text!r}")

    def peek(self):
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def next(self):
        token = self.peek()
        if token is None:
            raise ReferenceError(f"rule {self.text!r} ends too early")
        self.i += 1
        return token

    def expect(self, word):
        token = self.next()
        if token != word:
            raise ReferenceError(f"expected {word!r}, got {token!r} in {self.text!r}")

    def expression(self):
        node = self.conjunction()
        while self.peek() == "or":
            self.i += 1
            node = ("or", node, self.conjunction())
        return node

    def conjunction(self):
        node = self.factor()
        while self.peek() == "and":
            self.i += 1
            node = ("and", node, self.factor())
        return node

    def factor(self):
        if self.peek() == "(":
            self.i += 1
            node = self.expression()
            self.expect(")")
            return node
        return self.proposition()

    def proposition(self):
        variable = self.next()
        self.expect("is")
        hedges = []
        while self.peek() in HEDGES:
            hedges.append(self.next())
        term = self.next()
        if term == "any":
            hedges, term = ["any"], None
        return ("is", variable, hedges, term)


# --------------------------------------------------------------------------
# Exact piecewise-linear integration of an aggregated Mamdani/Larsen set.


def line_at(piece, x):
    """Value at x of the line through piece = (x0, x1, y0, y1)."""
    x0, x1, y0, y1 = piece
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0)


def crossing(x0, x1, d0, d1):
    """Where a linear difference going from d0 (at x0) to d1 (at x1) changes sign."""
    if (d0 < 0 < d1) or (d1 < 0 < d0):
        return x0 + (x1 - x0) * d0 / (d0 - d1)
    return None


def exact_aggregate(activated, lo, hi, implication, aggregation):
    """The aggregated set as linear pieces [(x0, x1, y0, y1)] over [lo, hi].

    `activated` is a list of (Term, w) with piecewise-linear terms. All
    arithmetic is done in Fractions: the floats of the rulebase and of the
    strengths are converted exactly, so the pieces are exact.
    """
    if implication not in ("minimum", "algebraic-product"):
        raise ReferenceError(f"exact integration with implication {implication}")
    if aggregation not in ("maximum", "bounded-sum", "unbounded-sum"):
        raise ReferenceError(f"exact integration with aggregation {aggregation}")
    lo, hi = Fraction(lo), Fraction(hi)
    terms = []
    xs = {lo, hi}
    for term, w in activated:
        if term.shape not in PIECEWISE_LINEAR:
            raise ReferenceError(f"{term.name}: {term.shape} is not piecewise linear")
        params = [Fraction(v) for v in term.params]
        terms.append((term.shape, params, Fraction(term.height), Fraction(w)))
        xs.update(b for b in pl_breakpoints(term.shape, params) if lo < b < hi)
    xs = sorted(xs)

    pieces = []
    for a, b in zip(xs, xs[1:]):
        # Each term is linear on (a, b): read it inside, extrapolate to the ends.
        lines = []
        for shape, params, height, w in terms:
            u, v = a + (b - a) / 3, a + 2 * (b - a) / 3
            fu = height * pl_membership(shape, params, u)
            fv = height * pl_membership(shape, params, v)
            slope = (fv - fu) / (v - u)
            lines.append((fu + slope * (a - u), fu + slope * (b - u), w))
        # Split where a clipped term meets its level.
        cuts = {a, b}
        if implication == "minimum":
            for ya, yb, w in lines:
                c = crossing(a, b, ya - w, yb - w)
                if c is not None:
                    cuts.add(c)
        cuts = sorted(cuts)
        for sa, sb in zip(cuts, cuts[1:]):

            def activated_ends(ya, yb, w):
                ys = [ya + (yb - ya) * (s - a) / (b - a) for s in (sa, sb)]
                if implication == "minimum":
                    return [min(w, y) for y in ys]
                return [w * y for y in ys]

            acts = [activated_ends(*line) for line in lines]
            # Split where two activated terms cross (max) or their sum meets 1.
            sub = {sa, sb}
            if aggregation == "maximum":
                for i in range(len(acts)):
                    for j in range(i + 1, len(acts)):
                        c = crossing(sa, sb, acts[i][0] - acts[j][0], acts[i][1] - acts[j][1])
                        if c is not None:
                            sub.add(c)
            elif aggregation == "bounded-sum":
                total = [sum(t[0] for t in acts), sum(t[1] for t in acts)]
                c = crossing(sa, sb, total[0] - 1, total[1] - 1)
                if c is not None:
                    sub.add(c)
            sub = sorted(sub)
            for ta, tb in zip(sub, sub[1:]):
                ends = []
                for t in (ta, tb):
                    ys = [y0 + (y1 - y0) * (t - sa) / (sb - sa) for y0, y1 in acts]
                    if aggregation == "maximum":
                        ends.append(max(ys) if ys else Fraction(0))
                    elif aggregation == "bounded-sum":
                        ends.append(min(Fraction(1), sum(ys)))
                    else:
                        ends.append(sum(ys))
                pieces.append((ta, tb, ends[0], ends[1]))
    return pieces


def exact_centroid(pieces):
    area = moment = Fraction(0)
    for x0, x1, y0, y1 in pieces:
        dx = x1 - x0
        area += dx * (y0 + y1) / 2
        moment += dx * (x0 * (2 * y0 + y1) + x1 * (y0 + 2 * y1)) / 6
    if area == 0:
        return None
    return float(moment / area)


def exact_bisector(pieces):
    """The x splitting the area in half (the leftmost such x)."""
    total = sum((x1 - x0) * (y0 + y1) / 2 for x0, x1, y0, y1 in pieces)
    if total == 0:
        return None
    half = total / 2
    acc = Fraction(0)
    for x0, x1, y0, y1 in pieces:
        area = (x1 - x0) * (y0 + y1) / 2
        if area > 0 and acc + area >= half:
            # Solve y0 t + s t^2 / 2 = r on this piece (s = slope), in the
            # cancellation-free form t = 2 r / (y0 + sqrt(y0^2 + 2 s r)).
            r = float(half - acc)
            s = float((y1 - y0) / (x1 - x0))
            y = float(y0)
            t = 2 * r / (y + math.sqrt(y * y + 2 * s * r))
            return float(x0) + t
        acc += area
    return float(pieces[-1][1])


# --------------------------------------------------------------------------
# The engine.


class Reference:
    def __init__(self, spec):
        self.spec = spec
        self.inputs = spec["inputs"]
        self.outputs = spec["outputs"]
        self.input_terms = [{t["name"]: Term(t) for t in v["terms"]} for v in self.inputs]
        self.output_terms = [{t["name"]: Term(t) for t in v["terms"]} for v in self.outputs]
        self.input_index = {v["name"]: i for i, v in enumerate(self.inputs)}
        self.output_index = {v["name"]: i for i, v in enumerate(self.outputs)}
        self.blocks = []
        for block in spec["rule_blocks"]:
            if not block.get("enabled", True):
                continue
            activation = block.get("activation", "general")
            if isinstance(activation, dict):
                activation = activation.get("method")
            if activation != "general":
                raise ReferenceError(f"activation {activation} is not implemented")
            rules = [Rule(text) for text in block.get("rules", [])]
            for table in block.get("tables", []):
                rules += [Rule(text, table.get("weight", 1.0)) for text in table_rules(table)]
            self.blocks.append((block, rules))

    def mentions_nan(self, node, x):
        if node[0] == "is":
            return math.isnan(x[self.input_index[node[1]]])
        return self.mentions_nan(node[1], x) or self.mentions_nan(node[2], x)

    def degree(self, node, x, block):
        if node[0] == "is":
            _, variable, hedges, term = node
            i = self.input_index[variable]
            if term is None:  # `is any`
                return 1.0
            mu = self.input_terms[i][term].membership(x[i])
            for hedge in reversed(hedges):
                mu = HEDGES[hedge](mu)
            return mu
        left = self.degree(node[1], x, block)
        right = self.degree(node[2], x, block)
        if node[0] == "and":
            return TNORMS[block.get("and", "minimum")](left, right)
        return SNORMS[block.get("or", "maximum")](left, right)

    def clamp_inputs(self, values):
        x = []
        for v, var in zip(values, self.inputs):
            lo, hi = var["range"]
            if var.get("lock_range", False) and not math.isnan(v):
                v = min(max(v, lo), hi)
            x.append(v)
        return x

    def activations(self, x):
        """[(output index, term name, strength, implication)] of the fired rules."""
        fired = []
        for block, rules in self.blocks:
            for rule in rules:
                if self.mentions_nan(rule.antecedent, x):
                    continue
                w = rule.weight * self.degree(rule.antecedent, x, block)
                if not w > 0:
                    continue
                for _, variable, hedges, term in rule.consequents:
                    if hedges:
                        raise ReferenceError("hedges in consequents are not implemented")
                    fired.append((self.output_index[variable], term, w,
                                  block.get("implication", "minimum")))
        return fired

    def evaluate(self, values, verify=None):
        x = self.clamp_inputs(values)
        fired = self.activations(x)
        result = []
        for o, out in enumerate(self.outputs):
            acts = [(t, w, imp) for oo, t, w, imp in fired if oo == o]
            value = self.defuzzify(o, out, acts, x, verify)
            if value is None:
                default = out.get("default")
                value = NAN if default is None else float(default)
            elif out.get("lock_range", False):
                value = min(max(value, out["range"][0]), out["range"][1])
            result.append(value)
        return x, result

    def defuzzify(self, o, out, acts, x, verify):
        if not acts:
            return None
        terms = self.output_terms[o]
        lo, hi = (float(v) for v in out["range"])
        defuzzifier = out.get("defuzzifier", "centroid")
        integral = defuzzifier not in ("weighted-average", "weighted-sum")
        # Absent: maximum for integral defuzzifiers, none for weighted ones.
        aggregation = out.get("aggregation", "maximum" if integral else None)
        if out.get("resolution") is not None:
            raise ReferenceError("fixed-resolution defuzzification is not implemented")
        if defuzzifier in ("centroid", "bisector"):
            implications = {imp for _, _, imp in acts}
            if len(implications) != 1:
                raise ReferenceError("mixed implications on one output")
            implication = implications.pop()
            aggregation = aggregation or "maximum"
            activated = [(terms[t], w) for t, w, _ in acts]
            pieces = exact_aggregate(activated, lo, hi, implication, aggregation)
            if defuzzifier == "centroid":
                value = exact_centroid(pieces)
            else:
                value = exact_bisector(pieces)
            if verify is not None and value is not None:
                verify(out["name"], defuzzifier, value,
                       brute_force(activated, lo, hi, implication, aggregation, defuzzifier))
            return value
        if defuzzifier in ("weighted-average", "weighted-sum"):
            pairs = [(t, w) for t, w, _ in acts]
            if aggregation is not None:
                combined = {}
                for t, w in pairs:
                    combined[t] = SNORMS[aggregation](combined[t], w) if t in combined else w
                pairs = list(combined.items())
            kind = out.get("weighted_type", "automatic")
            if kind == "automatic":
                every_ts = all(t.shape in TAKAGI_SUGENO for t in terms.values())
                kind = "takagi-sugeno" if every_ts else "tsukamoto"
            zs = []
            for t, w in pairs:
                if kind == "takagi-sugeno":
                    z = terms[t].takagi_sugeno_value(x)
                else:
                    z = terms[t].tsukamoto(w, lo, hi)
                    if verify is not None:
                        verify_tsukamoto(terms[t], w, z, lo, hi, verify)
                zs.append((w, z))
            total = sum(w * z for w, z in zs)
            if defuzzifier == "weighted-sum":
                return total
            weights = sum(w for w, _ in zs)
            return total / weights if weights > 0 else None
        raise ReferenceError(f"defuzzifier {defuzzifier} is not implemented")


def table_rules(table):
    """The rules a rule table stands for, row by row."""
    cells = table["cells"]
    if isinstance(cells, dict):
        row_terms, rows = list(cells.keys()), list(cells.values())
    else:
        row_terms, rows = table["row_terms"], cells
    rules = []
    for row_term, row in zip(row_terms, rows):
        for column_term, cell in zip(table["column_terms"], row):
            if cell:
                rules.append(f"if {table['rows']} is {row_term} and {table['columns']} is "
                             f"{column_term} then {table['output']} is {cell}")
    return rules


# --------------------------------------------------------------------------
# Brute-force checks (only with --verify).

BRUTE_FORCE_POINTS = 1_000_000


def brute_force(activated, lo, hi, implication, aggregation, defuzzifier):
    """Midpoint sums over 1e6 points, membership evaluated point by point in
    numpy with formulas written independently of `pl_membership`. Returns
    the value and the tolerance it is known to."""
    import numpy as np

    n = BRUTE_FORCE_POINTS
    dx = (hi - lo) / n
    xs = lo + (np.arange(n) + 0.5) * dx
    agg = np.zeros(n)
    for term, w in activated:
        mu = term.height * np_shape(term.shape, term.params, xs)
        act = np.minimum(w, mu) if implication == "minimum" else w * mu
        if aggregation == "maximum":
            agg = np.maximum(agg, act)
        elif aggregation == "bounded-sum":
            agg = np.minimum(1.0, agg + act)
        else:
            agg = agg + act
    # A posteriori bound of the midpoint rule's area error: exact on linear
    # pieces, at most (slope change) * dx^2 / 8 at a kink, and a jump J costs
    # at most J * dx / 2, which the same sum reads as a slope change 2 J / dx.
    slope_changes = float(np.sum(np.abs(np.diff(agg, 2)))) / dx
    area_error = slope_changes * dx * dx / 2 + 1e-15 * n * dx
    area = float(np.sum(agg)) * dx
    if defuzzifier == "centroid":
        value = float(np.sum(xs * agg) * dx / area)
        reach = max(abs(lo), abs(hi)) + abs(value)
        return value, area_error * reach / area + 1e-12 * (hi - lo)
    cumulative = np.cumsum(agg) * dx
    k = int(np.searchsorted(cumulative, cumulative[-1] / 2))
    # The right edge of the sample where half the area is reached: within one
    # sample, plus how far the area error moves the half-way point.
    level = float(np.min(agg[max(k - 1, 0):k + 2]))
    slack = area_error / level if level > 0 else hi - lo
    return float(lo + (k + 1) * dx), 1.5 * dx + slack


def np_shape(shape, p, xs):
    import numpy as np

    if shape == "triangle":
        a, b, c = p
        left = np.ones_like(xs) if b == a else (xs - a) / (b - a)
        right = np.ones_like(xs) if c == b else (c - xs) / (c - b)
        return np.clip(np.where(xs <= b, left, right), 0.0, 1.0) * ((xs >= a) & (xs <= c))
    if shape == "trapezoid":
        a, b, c, d = p
        left = np.ones_like(xs) if b == a else (xs - a) / (b - a)
        right = np.ones_like(xs) if d == c else (d - xs) / (d - c)
        return np.clip(np.minimum(left, right), 0.0, 1.0) * ((xs >= a) & (xs <= d))
    if shape == "rectangle":
        return ((xs >= p[0]) & (xs <= p[1])).astype(float)
    if shape == "ramp":
        s, e = p
        return np.clip((xs - s) / (e - s), 0.0, 1.0)
    if shape == "discrete":
        return np.interp(xs, p[0::2], p[1::2])
    raise ReferenceError(f"no brute force for {shape}")


def verify_tsukamoto(term, w, z, lo, hi, verify):
    """z must give back w, unless it was clamped to an end of the range."""
    if lo < z < hi:
        verify(term.name, "tsukamoto inverse", term.membership(z), (w, 1e-12))


class Verifier:
    """Collects the checks: exact value vs (independent value, tolerance)."""

    def __init__(self):
        self.checked = 0
        self.worst = 0.0
        self.failures = []

    def __call__(self, name, what, exact, independent):
        approximate, tolerance = independent
        self.checked += 1
        error = abs(exact - approximate)
        self.worst = max(self.worst, error)
        if not error <= tolerance:
            self.failures.append(f"{name} {what}: exact {exact!r} vs independent "
                                 f"{approximate!r} (tolerance {tolerance:g})")


def self_test(cases, seed):
    """Random piecewise-linear aggregated sets (every PL shape, both
    implications, the three PL aggregations, heights, jumps, terms sticking
    out of the range): exact centroid and bisector vs brute force."""
    import random

    rng = random.Random(seed)
    verifier = Verifier()

    def random_term(lo, hi):
        shape = rng.choice(sorted(PIECEWISE_LINEAR))
        def pts(n):
            return sorted(rng.uniform(lo - 2, hi + 2) for _ in range(n))
        if shape == "triangle":
            params = pts(3)
        elif shape == "trapezoid":
            params = pts(4)
        elif shape == "rectangle":
            params = pts(2)
        elif shape == "ramp":
            params = pts(2)
            if rng.random() < 0.5:
                params.reverse()
        else:
            xs = pts(rng.randint(2, 5))
            params = [v for x in xs for v in (x, rng.random())]
        if rng.random() < 0.2 and shape in ("triangle", "trapezoid"):
            params[1] = params[0]  # a vertical left edge
        height = 1.0 if rng.random() < 0.7 else rng.uniform(0.2, 1.0)
        return Term({"name": shape, "shape": shape, "params": params, "height": height})

    for _ in range(cases):
        lo = rng.uniform(-10, 10)
        hi = lo + rng.uniform(1, 20)
        activated = [(random_term(lo, hi), rng.uniform(0.05, 1.0))
                     for _ in range(rng.randint(1, 4))]
        implication = rng.choice(["minimum", "algebraic-product"])
        aggregation = rng.choice(["maximum", "bounded-sum", "unbounded-sum"])
        pieces = exact_aggregate(activated, lo, hi, implication, aggregation)
        for defuzzifier, exact in (("centroid", exact_centroid(pieces)),
                                   ("bisector", exact_bisector(pieces))):
            if exact is None:
                continue
            independent = brute_force(activated, lo, hi, implication, aggregation, defuzzifier)
            verifier(f"{implication}/{aggregation}", defuzzifier, exact, independent)
    print(f"self-test: {verifier.checked} random defuzzifications (seed {seed}), "
          f"worst difference {verifier.worst:.3g}", file=sys.stderr)
    if verifier.failures or verifier.checked == 0:
        print("\n".join(verifier.failures) or "nothing verified", file=sys.stderr)
        return 1
    return 0


# --------------------------------------------------------------------------


def fmt(v):
    return "nan" if math.isnan(v) else "%.17g" % v


def load(path):
    with open(path, encoding="utf-8") as f:
        return Reference(json.load(f))


def read_csv(path, names):
    with open(path, newline="", encoding="utf-8") if path != "-" else sys.stdin as f:
        rows = [r for r in csv.reader(f) if r]
    header = [h.strip() for h in rows[0]]
    missing = [n for n in names if n not in header]
    if missing:
        raise SystemExit(f"{path}: missing input column(s) {missing}")
    cols = [header.index(n) for n in names]
    return [[float(row[c]) for c in cols] for row in rows[1:]]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("rules", nargs="?", help="JSON rulebase")
    parser.add_argument("csv", nargs="?", help="CSV of inputs (header = input names), '-' for stdin")
    parser.add_argument("--verify", action="store_true",
                        help="check each exact integral against a 1e6-point brute force")
    parser.add_argument("--self-test", type=int, metavar="CASES",
                        help="check the exact integration on CASES random sets and exit")
    parser.add_argument("--seed", type=int, default=20240601, help="seed of --self-test")
    args = parser.parse_args(argv)
    if args.self_test is not None:
        return self_test(args.self_test, args.seed)
    if args.rules is None or args.csv is None:
        parser.error("RULES and CSV are required")

    ref = load(args.rules)
    names = [v["name"] for v in ref.inputs]
    samples = read_csv(args.csv, names)
    verifier = Verifier() if args.verify else None
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(names + [v["name"] for v in ref.outputs])
    for values in samples:
        _, y = ref.evaluate(values, verifier)
        out.writerow([fmt(v) for v in values + y])
    if verifier is not None:
        print(f"verified {verifier.checked} defuzzifications, worst difference "
              f"{verifier.worst:.3g}", file=sys.stderr)
        if verifier.failures or verifier.checked == 0:
            print("\n".join(verifier.failures) or "nothing verified", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
