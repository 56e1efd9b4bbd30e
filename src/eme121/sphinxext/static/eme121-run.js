// eme121-run.js: a course model run in the reader's browser, step for step as the Python compiled
// path runs it (eme121.simulation.driver.simulate(model, t_end, method="DOP853",
// engine="compiled", on_limit="stop")): the same validation and words, the same pieces between
// the input breakpoints, the same checks (a state limit or a condition stops the run at its
// crossing, an input switch sets its parameters and the run goes on), the same DOP853
// (eme121-dop853.js) and sampling.
//
// API
// ---
//   eme121.simulate(model, values, tEnd, {nSamples = 201, tEval, rtol = 1e-9, atol = 1e-11,
//                                         maxEvaluations = 3000000}) -> result
//     model: a model module (eme121.web.models: window.eme121Models[id] in a page, require() in
//     Node); values: one object of parameter and initial-condition names (SI) overriding the
//     defaults, {m: 2, theta0: 0.3} (an initial condition also by its state's name, {theta: 0.3});
//     tEnd (s) > 0; nSamples >= 2 evenly spaced times in [0, tStop], or tEval (increasing times;
//     those in [0, tStop] are kept).
//   eme121.run(modelId, values, tEnd, nSamples) -> result
//     the model from eme121.models[modelId] (a registry the caller may fill, as Node's tests do:
//     eme121.models.lab1 = require(".../lab1.js")), else window.eme121Models[modelId].
//   result = {model, t: Float64Array, states: {name: Float64Array}, outputs: {name: Float64Array},
//             energy: Float64Array | null,
//             status: "completed" | "condition:<name>" | "limit:<state>" | "failed" | "error",
//             message, tStop, nfev, segments: [{t0, t1, params}], ms}
//     "completed": reached tEnd ("reached t_end"); "limit:<state>" / "condition:<name>": the run
//     stopped where the state left its range / the condition stopped holding (tStop is that
//     time, the message says why); "failed": the integrator could not go on (the budget of
//     right-hand-side evaluations spent, a rate not finite, the step too small: Python raises a
//     SimulationError there), the samples cover [0, tStop], the part integrated before the failure;
//     "error": a value is not valid (the message names it, its meaning and its valid range, as
//     Python's ParameterError does), no samples. ms is the wall time of the call.
//   eme121.useTableau(tableau): the DOP853 tableau to use (found by itself: window.
//     eme121Dop853Tableau in a page, ./eme121-dop853-tableau.js beside this file in Node).
//   eme121.formatG(x, precision): Python's format(x, ".<precision>g") (the messages' numbers).
//
// The parameter rules (Model.param_rules: an inequality among the parameters, such as lab 3's
// L > R) are checked as Python checks them, on their margins printed with the model.
(function (root, factory) {
  const lib = factory(root);
  if (typeof module === "object" && module.exports) module.exports = lib;
  else root.eme121 = Object.assign(root.eme121 || {}, lib);
})(typeof self !== "undefined" ? self : this, function (root) {
  "use strict";

  const inNode = typeof module === "object" && module.exports && typeof require === "function";
  const dop = inNode ? require("./eme121-dop853.js") : root.eme121Dop853;
  if (!dop) throw new Error("eme121-run.js: load eme121-dop853.js first");

  let tableau = null;
  let coef = null;

  function findTableau() {
    if (root && root.eme121Dop853Tableau) return root.eme121Dop853Tableau;
    if (inNode) {
      try {
        return require("./eme121-dop853-tableau.js");
      } catch (e) {
        return null;
      }
    }
    return null;
  }

  function useTableau(t) {
    tableau = t;
    coef = dop.coefficients(t);
    return coef;
  }

  function coefficients() {
    if (coef === null) {
      const found = tableau || findTableau();
      if (!found) {
        throw new Error("eme121-run.js: no DOP853 tableau: load eme121-dop853-tableau.js first " +
                        "(or call eme121.useTableau(tableau))");
      }
      useTableau(found);
    }
    return coef;
  }

  const DEFAULTS = {nSamples: 201, rtol: 1e-9, atol: 1e-11, maxEvaluations: 3000000};
  const EPS = 2.220446049250313e-16;  // np.finfo(float).eps
  const models = {};  // the registry of eme121.run (then window.eme121Models)

  // the typed arrays of runs, kept for the next run (a page runs a model again at every slider
  // move; allocating them afresh made a third of lab 1's run garbage collection)
  const workspaces = {};  // "n/checks" -> the loop's workspace
  const stores = {};  // n -> free storage for a piece's steps
  const STORES_KEPT = 8;

  function workspaceFor(n, nChecks) {
    const key = n + "/" + nChecks;
    return workspaces[key] || (workspaces[key] = dop.workspace(n, nChecks));
  }

  function takeStore(n) {
    const free = stores[n];
    return free && free.length ? free.pop() : dop.storage(n);
  }

  function giveBack(segments) {
    for (const seg of segments) {
      const store = seg.dense.store;
      const free = stores[store.n] || (stores[store.n] = []);
      if (free.length < STORES_KEPT && free.indexOf(store) < 0) free.push(store);
    }
  }

  function now() {
    if (typeof performance !== "undefined" && performance.now) return performance.now();
    return Date.now();
  }

  // --- Python's words --------------------------------------------------------------------------

  // format(x, ".<precision>g")
  function formatG(x, precision) {
    let p = precision === undefined ? 6 : precision;
    if (p === 0) p = 1;
    if (x !== x) return "nan";
    if (x === Infinity) return "inf";
    if (x === -Infinity) return "-inf";
    const sign = (x < 0 || Object.is(x, -0)) ? "-" : "";
    const a = Math.abs(x);
    if (a === 0) return sign + "0";
    const parts = a.toExponential(p - 1).split("e");
    const exp = parseInt(parts[1], 10);
    let s;
    if (exp >= -4 && exp < p) {
      s = a.toFixed(p - 1 - exp);
      if (s.indexOf(".") >= 0) s = s.replace(/0+$/, "").replace(/\.$/, "");
    } else {
      let m = parts[0];
      if (m.indexOf(".") >= 0) m = m.replace(/0+$/, "").replace(/\.$/, "");
      s = m + "e" + (exp < 0 ? "-" : "+") + String(Math.abs(exp)).padStart(2, "0");
    }
    return sign + s;
  }

  // repr(float(x))
  function floatRepr(x) {
    if (x !== x) return "nan";
    if (x === Infinity) return "inf";
    if (x === -Infinity) return "-inf";
    if (x === 0) return Object.is(x, -0) ? "-0.0" : "0.0";
    const parts = Math.abs(x).toExponential().split("e");
    const exp = parseInt(parts[1], 10);
    const digits = parts[0].replace(".", "");
    let s;
    if (exp >= -4 && exp < 16) {
      if (exp >= 0) {
        const whole = digits.length > exp + 1 ? digits.slice(0, exp + 1)
          : digits + "0".repeat(exp + 1 - digits.length);
        s = whole + "." + (digits.slice(exp + 1) || "0");
      } else {
        s = "0." + "0".repeat(-exp - 1) + digits;
      }
    } else {
      s = digits[0] + (digits.length > 1 ? "." + digits.slice(1) : "") + "e" +
        (exp < 0 ? "-" : "+") + String(Math.abs(exp)).padStart(2, "0");
    }
    return (x < 0 ? "-" : "") + s;
  }

  // repr() of what a caller passed (a whole number as Python shows an int)
  function repr(value) {
    if (typeof value === "number") {
      return Number.isInteger(value) && Math.abs(value) < 1e16 ? String(value) : floatRepr(value);
    }
    if (typeof value === "string") return "'" + value + "'";
    if (value === undefined) return "undefined";
    if (value === null) return "None";
    if (typeof value === "boolean") return value ? "True" : "False";
    try {
      return JSON.stringify(value);
    } catch (e) {
      return String(value);
    }
  }

  function bound(x, infinite) {
    return x === null || x === undefined ? infinite : x;
  }

  // Param.range_text
  function rangeText(row) {
    const low = bound(row.low, -Infinity), high = bound(row.high, Infinity);
    const lo = row.strictLow || low === -Infinity ? "(" : "[";
    const hi = row.strictHigh || high === Infinity ? ")" : "]";
    const unit = row.unit ? " " + row.unit : "";
    return lo + formatG(low) + ", " + formatG(high) + hi + unit;
  }

  // driver._range_text of a state limit
  function limitText(lim) {
    const low = bound(lim.low, -Infinity), high = bound(lim.high, Infinity);
    if (high === Infinity) return lim.state + " > " + formatG(low);
    if (low === -Infinity) return lim.state + " < " + formatG(high);
    return formatG(low) + " < " + lim.state + " < " + formatG(high);
  }

  function ValueProblem(message) {
    this.message = message;
  }

  // Param.check: the value, or a ValueProblem naming the parameter, its meaning and its range
  function checkValue(row, value) {
    if (typeof value !== "number") {
      throw new ValueProblem(row.name + " (" + row.meaning + ") must be a number in " +
                             rangeText(row) + ", got " + repr(value));
    }
    const low = bound(row.low, -Infinity), high = bound(row.high, Infinity);
    let ok = isFinite(value);
    ok = ok && (row.strictLow ? value > low : value >= low);
    ok = ok && (row.strictHigh ? value < high : value <= high);
    if (!ok) {
      throw new ValueProblem(row.name + " (" + row.meaning + ") must be in " + rangeText(row) +
                             ", got " + repr(value));
    }
    return value;
  }

  // --- what a model module gives, once per model ---------------------------------------------

  const infoCache = typeof WeakMap === "function" ? new WeakMap() : null;

  function infoOf(model) {
    let info = infoCache && infoCache.get(model);
    if (info) return info;
    const states = model.states;
    const checks = model.checks || [];
    const directions = new Float64Array(checks.length);
    for (let i = 0; i < checks.length; i++) directions[i] = checks[i].direction;
    const paramIndex = {};
    model.params.forEach(function (row, i) { paramIndex[row.name] = i; });
    const initialIndex = {};
    model.initial.forEach(function (row, i) { initialIndex[row.name] = i; });
    const initialSlot = model.initial.map(function (row, i) {
      const j = states.indexOf(row.state);
      return j >= 0 ? j : i;
    });
    const outputNames = outputNamesOf(model);
    info = {
      n: states.length, states: states, checks: checks, directions: directions,
      paramIndex: paramIndex, initialIndex: initialIndex, initialSlot: initialSlot,
      outputNames: outputNames, nOutputs: outputNames.length,
      nBreakpoints: model.nBreakpoints || 0,
      limits: model.limits || [], conditions: model.conditions || [],
      switches: model.switches || {},
    };
    if (infoCache) infoCache.set(model, info);
    return info;
  }

  // the names outputs() writes, in its order: the table's list (outputNames, or outputs where
  // the function does not take that name), else the units' keys that are neither t, the energy,
  // a state nor a parameter (the table lists the units of t, energy, states, outputs, params)
  function outputNamesOf(model) {
    if (Array.isArray(model.outputNames)) return model.outputNames.slice();
    if (Array.isArray(model.outputs)) return model.outputs.slice();
    const other = {t: 1, energy: 1};
    model.states.forEach(function (s) { other[s] = 1; });
    model.params.forEach(function (r) { other[r.name] = 1; });
    return Object.keys(model.units || {}).filter(function (k) { return !other[k]; });
  }

  function paramVector(model, params) {
    return Float64Array.from(model.params.map(function (row) { return params[row.name]; }));
  }

  // the input jump times of the parameters p: finite ones, sorted (Bound.breakpoints)
  function breakpointsOf(model, info, p) {
    if (!info.nBreakpoints || !model.breakpoints) return [];
    const out = new Float64Array(info.nBreakpoints);
    model.breakpoints(0.0, null, p, out);
    return Array.from(out).filter(function (x) { return isFinite(x); })
      .sort(function (a, b) { return a - b; });
  }

  function conditionOf(info, name) {
    return info.conditions.find(function (c) { return c.name === name; }) ||
      {name: name, holds: "", why: ""};
  }

  function limitOf(info, state) {
    return info.limits.find(function (l) { return l.state === state; }) ||
      {state: state, low: null, high: null, guard: 0, why: ""};
  }

  // --- validation: driver.request, Model.split / validate / y0, driver._check_start -----------

  // Model._check_rules: every parameter rule (an inequality among the parameters, its margin
  // printed with the model) on the checked values, in Python's words
  function checkRules(model, params) {
    const rules = model.paramRules || [];
    if (!rules.length) return;
    const out = new Float64Array(rules.length);
    model.paramRulesMargins(0, null, paramVector(model, params), out);
    rules.forEach(function (rule, i) {
      const m = out[i];
      if (rule.strict ? m > 0 : m >= 0) return;  // NaN breaks it too
      const used = model.params.filter(function (r) {
        return new RegExp("\\b" + r.name.replace(/[.*+?^${}()|[\]\\]/g, "\\$&") + "\\b").test(rule.holds);
      });
      const got = used.map(function (r) { return r.name + " = " + formatG(params[r.name]); }).join(", ");
      throw new ValueProblem(model.id + ": the parameters must satisfy " + rule.holds + " (" +
                             rule.why + "); got " + got);
    });
  }

  function request(model, info, values, tEnd, options) {
    values = values || {};
    if (typeof values !== "object") {
      throw new ValueProblem("values must be an object of parameter and initial-condition " +
                             "names, got " + repr(values));
    }
    // Model.split: parameters and initial conditions from one object of names
    const givenParams = {}, givenInitial = {};
    for (const name of Object.keys(values)) {
      if (Object.prototype.hasOwnProperty.call(info.paramIndex, name)) {
        givenParams[name] = values[name];
      } else if (Object.prototype.hasOwnProperty.call(info.initialIndex, name) ||
                 Object.prototype.hasOwnProperty.call(info.initialIndex, name + "0")) {
        givenInitial[name] = values[name];
      } else {
        throw new ValueProblem("unknown name '" + name + "' for model " + model.id +
                               "; parameters: " + model.params.map(function (r) { return r.name; }).join(", ") +
                               "; initial conditions: " + model.initial.map(function (r) { return r.name; }).join(", "));
      }
    }
    // Model.validate: the defaults overridden, every value checked
    const params = {};
    for (const row of model.params) {
      const value = Object.prototype.hasOwnProperty.call(givenParams, row.name)
        ? givenParams[row.name] : row.default;
      params[row.name] = checkValue(row, value);
    }
    checkRules(model, params);
    // driver.request
    if (typeof tEnd !== "number") {
      throw new ValueProblem("tEnd must be a number in (0, inf) s, got " + repr(tEnd));
    }
    if (!(isFinite(tEnd) && tEnd > 0)) {
      throw new ValueProblem("tEnd must be in (0, inf) s, got " + repr(tEnd));
    }
    const nSamples = options.nSamples === undefined ? DEFAULTS.nSamples : options.nSamples;
    if (!(Number.isInteger(nSamples) && nSamples >= 2)) {
      throw new ValueProblem("nSamples must be an integer >= 2, got " + repr(nSamples));
    }
    const maxEvaluations = options.maxEvaluations === undefined ? DEFAULTS.maxEvaluations
      : options.maxEvaluations;
    if (!(typeof maxEvaluations === "number" && maxEvaluations >= 1 &&
          Number.isInteger(maxEvaluations))) {
      throw new ValueProblem("maxEvaluations must be a whole number >= 1, got " +
                             repr(maxEvaluations));
    }
    let tEval = null;
    if (options.tEval !== undefined && options.tEval !== null) {
      const te = options.tEval;
      let ok = te && typeof te.length === "number" && te.length > 0;
      for (let i = 0; ok && i < te.length; i++) {
        ok = typeof te[i] === "number" && !(te[i] !== te[i]) && (i === 0 || te[i] >= te[i - 1]);
      }
      if (!ok) throw new ValueProblem("tEval must be a non-empty increasing array of times");
      tEval = Float64Array.from(te);
    }
    // Model.y0: the initial state, each condition checked
    const merged = {};
    for (const row of model.initial) merged[row.name] = row.default;
    for (const name of Object.keys(givenInitial)) {
      const key = Object.prototype.hasOwnProperty.call(info.initialIndex, name) ? name : name + "0";
      merged[key] = givenInitial[name];
    }
    const y0 = new Float64Array(info.n);
    model.initial.forEach(function (row, i) {
      y0[info.initialSlot[i]] = checkValue(row, merged[row.name]);
    });
    const p = paramVector(model, params);
    checkStart(model, info, p, y0);
    const rtol = options.rtol === undefined ? DEFAULTS.rtol : options.rtol;
    const atol = options.atol === undefined ? DEFAULTS.atol : options.atol;
    for (const [name, tol] of [["rtol", rtol], ["atol", atol]]) {
      if (!(typeof tol === "number" && tol > 0 && tol < 1)) {
        throw new ValueProblem(name + " must be in (0, 1), got " + repr(tol));
      }
    }
    return {tEnd: tEnd, nSamples: nSamples, tEval: tEval, maxEvaluations: maxEvaluations,
            rtol: rtol, atol: atol, params: params, p: p, y0: y0};
  }

  // driver._check_start: the initial state inside every limit (with its guard), every condition
  function checkStart(model, info, p, y) {
    for (const lim of info.limits) {
      const v = y[info.states.indexOf(lim.state)];
      const low = bound(lim.low, -Infinity), high = bound(lim.high, Infinity);
      const guard = lim.guard || 0;
      if (!(low + guard < v && v < high - guard)) {
        throw new ValueProblem(model.id + ": initial " + lim.state + " = " + formatG(v) +
                               " is outside the valid range " + limitText(lim) + " (guard " +
                               formatG(guard) + "): " + lim.why);
      }
    }
    if (!info.checks.some(function (c) { return c.kind === "condition"; })) return;
    const g = new Float64Array(info.checks.length);
    model.margins(0.0, y, p, g);
    info.checks.forEach(function (c, i) {
      if (c.kind !== "condition") return;
      const value = g[i];
      if (!(value >= 0)) {  // also catches NaN
        const cond = conditionOf(info, c.name);
        throw new ValueProblem(model.id + ": the initial state violates condition '" + cond.name +
                               "' (" + cond.holds + "; margin " + formatG(value, 3) + "): " +
                               cond.why);
      }
    });
  }

  // --- the run: driver._integrate, pieces.compiled_piece, driver._fire ------------------------

  function Failure(message, dense) {
    this.message = message;
    this.dense = dense;
  }

  function stateText(info, dense) {
    const n = info.n, k = dense.nSteps;
    const parts = info.states.map(function (s, i) {
      const v = Math.round(dense.ys[k * n + i] * 1e6) / 1e6;
      return "'" + s + "': " + floatRepr(v);
    });
    return "{" + parts.join(", ") + "}";
  }

  // one piece from t0 to t1 (pieces.compiled_piece): {tHit, yHit, dense, fired (check index or
  // -1), nfev}, or a Failure thrown
  function piece(model, info, run, t0, t1, y0) {
    const checks = info.checks;
    const active = run.active;
    for (let i = 0; i < checks.length; i++) {
      // the model's switches fire once: a used one is off for the rest of the run
      active[i] = checks[i].kind !== "switch" || run.pending.indexOf(checks[i].name) >= 0 ? 1 : 0;
    }
    const res = dop.integrate(model.rhs, model.margins, t0, t1, y0, run.p, run.rtol, run.atol,
                              run.maxEvaluations - run.used, info.directions, active, run.coef,
                              run.work, takeStore(info.n));
    run.used += res.nfev;
    const dense = res.dense;
    if (res.status === dop.BUDGET_SPENT) {
      run.failedNfev = res.nfev;
      throw new Failure(model.id + ": more than " + run.maxEvaluations + " right-hand-side " +
                        "evaluations before t = " + formatG(dense.tMax) + " s of t_end = " +
                        formatG(run.tEnd) + " s with method DOP853; the problem is probably " +
                        "stiff for this method: try a shorter t_end", dense);
    }
    if (res.status === dop.NOT_FINITE) {
      run.failedNfev = res.nfev;
      throw new Failure(model.id + ": the rates are not finite near t = " + formatG(dense.tMax) +
                        " s (state " + stateText(info, dense) + "); check the parameters", dense);
    }
    if (res.status === dop.STEP_TOO_SMALL) {
      run.failedNfev = res.nfev;
      throw new Failure(model.id + ": the compiled DOP853 failed near t = " +
                        formatG(dense.tMax) + " s: " + dop.STATUS[dop.STEP_TOO_SMALL][1], dense);
    }
    const n = info.n;
    if (res.status === dop.REACHED) {
      return {tHit: dense.tMax, yHit: Float64Array.from(dense.ys.subarray(dense.nSteps * n)),
              dense: dense, fired: -1, nfev: res.nfev};
    }
    // a margin crossed zero over the last step: locate the earliest crossing exactly
    const ta = dense.ts[dense.nSteps - 1], tb = dense.ts[dense.nSteps];
    const y = run.yTmp, g = run.gTmp, p = run.p;
    let bestT = tb, best = -1;
    for (let j = 0; j < checks.length; j++) {
      if (!res.fired[j]) continue;
      const margin = function (t) {
        model.margins(t, dop.denseAt(dense, t, y), p, g);
        return g[j];
      };
      const ga = margin(ta), gb = margin(tb);
      let tj;
      if (ga * gb > 0) {
        tj = tb;
      } else {
        if (ga !== ga || gb !== gb) {
          throw new Failure(model.id + ": the margin of " + checks[j].label + " is not finite " +
                            "near t = " + formatG(tb) + " s; check the parameters", dense);
        }
        const found = dop.brentq(function (t) {
          const v = margin(t);
          if (v !== v) throw new Failure(model.id + ": the margin of " + checks[j].label +
                                         " is not finite near t = " + formatG(t) + " s", dense);
          return v;
        }, ta, tb, 1e-14, 4 * EPS, 100);
        if (!found.converged) {
          throw new Failure(model.id + ": locating the crossing of " + checks[j].label +
                            " failed near t = " + formatG(tb) + " s (" + found.flag + ")", dense);
        }
        tj = found.root;
      }
      if (best < 0 || tj < bestT) {
        bestT = tj;
        best = j;
      }
    }
    dense.tMax = bestT;
    return {tHit: bestT, yHit: Float64Array.from(dop.denseAt(dense, bestT, y)), dense: dense,
            fired: best, nfev: res.nfev};
  }

  // what a fired check does (driver._fire): {status, message} where the run stops, null where an
  // input switched and the run goes on
  function fire(model, info, run, index, t, y) {
    const check = info.checks[index];
    if (check.kind === "limit") {
      const lim = limitOf(info, check.name);
      const value = y[info.states.indexOf(check.name)];
      return {status: "limit:" + check.name,
              message: model.id + ": state " + check.name + " = " + formatG(value) + " at t = " +
                formatG(t) + " s left its valid range " + limitText(lim) + ": " + lim.why +
                ". Choose parameters or initial conditions that keep " + check.name +
                " in range."};
    }
    if (check.kind === "condition") {
      const cond = conditionOf(info, check.name);
      const g = new Float64Array(info.checks.length);
      model.margins(t, y, run.p, g);
      return {status: "condition:" + check.name,
              message: model.id + ": condition '" + cond.name + "' (" + cond.holds +
                ") stops holding at t = " + formatG(t) + " s (margin " + formatG(g[index], 3) +
                "): " + cond.why + ". The model's equations do not describe the motion after " +
                "this."};
    }
    // an input switch: its parameters set, the run goes on with it off
    run.pending.splice(run.pending.indexOf(check.name), 1);
    const set = info.switches[check.name] || {};
    const params = Object.assign({}, run.params);
    for (const name of Object.keys(set)) {
      const i = info.paramIndex[name];
      if (i === undefined) {
        throw new ValueProblem("unknown parameter '" + name + "' for model " + model.id +
                               " (set by the switch " + check.name + ")");
      }
      params[name] = checkValue(model.params[i], set[name]);
    }
    run.params = params;
    run.p = paramVector(model, params);
    return null;
  }

  function integrateRun(model, info, run) {
    let t0 = 0.0, y = run.y0;
    const segments = run.segments;
    for (;;) {
      // the next input jump ends this piece: the integrator restarts exactly there
      const bps = breakpointsOf(model, info, run.p);
      let tStop = run.tEnd;
      for (let i = 0; i < bps.length; i++) {
        if (t0 < bps[i] && bps[i] < run.tEnd) { tStop = bps[i]; break; }
      }
      let pc;
      try {
        pc = piece(model, info, run, t0, tStop, y);
      } catch (e) {
        if (e instanceof Failure && e.dense) {
          run.nfev += run.failedNfev || 0;
          segments.push({t0: t0, t1: e.dense.tMax, dense: e.dense, params: run.params,
                         p: run.p});
        }
        throw e;
      }
      run.nfev += pc.nfev;
      segments.push({t0: t0, t1: pc.tHit, dense: pc.dense, params: run.params, p: run.p});
      if (pc.fired < 0) {
        if (tStop >= run.tEnd) return {status: "completed", message: "reached t_end"};
        t0 = tStop;  // a breakpoint: go on with the same parameters
        y = pc.yHit;
        continue;
      }
      const stop = fire(model, info, run, pc.fired, pc.tHit, pc.yHit);
      if (stop !== null) return stop;
      t0 = pc.tHit;
      y = pc.yHit;
      if (t0 >= run.tEnd) return {status: "completed", message: "reached t_end"};
    }
  }

  // numpy.linspace(0, stop, num)
  function linspace(start, stop, num) {
    const out = new Float64Array(num);
    const div = num - 1;
    const delta = stop - start;
    const step = delta / div;
    for (let i = 0; i < num; i++) out[i] = step === 0 ? (i / div) * delta + start : i * step + start;
    if (num > 1) out[num - 1] = stop;
    return out;
  }

  // driver._sampled, Result.at and Result._by_segment: each time in the first segment that ends
  // at or after it, the outputs and energy with that segment's parameters
  function sampled(model, info, run, result) {
    const segments = run.segments;
    const tFinal = segments[segments.length - 1].t1;
    let times;
    if (run.tEval === null) {
      times = linspace(0.0, tFinal, run.nSamples);
    } else {
      times = run.tEval.filter(function (t) { return t >= 0 && t <= tFinal; });
    }
    const m = times.length, n = info.n;
    const states = info.states.map(function () { return new Float64Array(m); });
    const nOut = info.nOutputs;
    const outputs = typeof model.outputs === "function" ? info.outputNames : [];
    const outArrays = outputs.map(function () { return new Float64Array(m); });
    const energy = model.hasEnergy && model.energy ? new Float64Array(m) : null;
    const y = new Float64Array(n), o = new Float64Array(Math.max(nOut, 1));
    let k = 0;
    for (let i = 0; i < m; i++) {
      const t = times[i];
      while (k < segments.length - 1 && segments[k].t1 < t) k++;
      const seg = segments[k];
      dop.denseAt(seg.dense, t, y);
      for (let j = 0; j < n; j++) states[j][i] = y[j];
      if (outArrays.length) {
        model.outputs(t, y, seg.p, o);
        for (let j = 0; j < outArrays.length; j++) outArrays[j][i] = o[j];
      }
      if (energy) energy[i] = model.energy(0.0, y, seg.p);
    }
    result.t = times;
    info.states.forEach(function (s, j) { result.states[s] = states[j]; });
    outputs.forEach(function (name, j) { result.outputs[name] = outArrays[j]; });
    result.energy = energy;
    result.tStop = tFinal;
  }

  function emptyResult(model, status, message) {
    const states = {}, outputs = {};
    ((model && model.states) || []).forEach(function (s) { states[s] = new Float64Array(0); });
    (model ? infoOf(model).outputNames : []).forEach(function (s) {
      outputs[s] = new Float64Array(0);
    });
    return {model: model && model.id, t: new Float64Array(0), states: states, outputs: outputs,
            energy: model && model.hasEnergy ? new Float64Array(0) : null, status: status,
            message: message, tStop: 0, nfev: 0, segments: [], ms: 0};
  }

  function simulate(model, values, tEnd, options) {
    const start = now();
    options = options || {};
    if (!model || !model.states || !model.params || !model.rhs) {
      const r = emptyResult(null, "error", "simulate needs a model module (eme121.web.models), " +
                            "got " + repr(model && model.id));
      r.ms = now() - start;
      return r;
    }
    const info = infoOf(model);
    let req;
    try {
      req = request(model, info, values, tEnd, options);
    } catch (e) {
      if (!(e instanceof ValueProblem)) throw e;
      const r = emptyResult(model, "error", e.message);
      r.ms = now() - start;
      return r;
    }
    const run = {
      tEnd: req.tEnd, nSamples: req.nSamples, tEval: req.tEval, rtol: req.rtol, atol: req.atol,
      maxEvaluations: req.maxEvaluations, params: req.params, p: req.p, y0: req.y0,
      coef: coefficients(), work: workspaceFor(info.n, info.checks.length),
      active: new Uint8Array(info.checks.length), yTmp: new Float64Array(info.n),
      gTmp: new Float64Array(Math.max(info.checks.length, 1)),
      pending: Object.keys(info.switches), used: 0, nfev: 0, segments: [],
    };
    const result = emptyResult(model, "completed", "");
    let outcome;
    try {
      outcome = integrateRun(model, info, run);
    } catch (e) {
      if (e instanceof ValueProblem) {
        outcome = {status: "error", message: e.message};
      } else if (e instanceof Failure) {
        outcome = {status: "failed", message: e.message};
      } else {
        throw e;
      }
    }
    result.status = outcome.status;
    result.message = outcome.message;
    result.nfev = run.nfev;
    if (run.segments.length) sampled(model, info, run, result);
    giveBack(run.segments);
    result.segments = run.segments.map(function (s) {
      return {t0: s.t0, t1: s.t1, params: Object.assign({}, s.params)};
    });
    result.ms = now() - start;
    return result;
  }

  function run(modelId, values, tEnd, nSamples) {
    const found = models[modelId] ||
      (root && root.eme121Models ? root.eme121Models[modelId] : undefined);
    if (!found) {
      const known = Object.keys(models).concat(
        root && root.eme121Models ? Object.keys(root.eme121Models) : []);
      return emptyResult(null, "error", "unknown model " + repr(modelId) + "; loaded: " +
                         (known.length ? known.join(", ") : "none"));
    }
    return simulate(found, values, tEnd, nSamples === undefined ? {} : {nSamples: nSamples});
  }

  return {simulate: simulate, run: run, models: models, useTableau: useTableau,
          formatG: formatG, floatRepr: floatRepr, linspace: linspace, DEFAULTS: DEFAULTS};
});
