// The stsopt report page: the front, the crane's animation, the charts and the verdict, drawn as
// plain SVG from the JSON in #stsopt-data (SI units; data.units names the human units to draw).
"use strict";
(function () {
  const SVG = "http://www.w3.org/2000/svg";
  const COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"];
  const data = JSON.parse(document.getElementById("stsopt-data").textContent);

  // ---- small helpers ----
  function el(name, attributes, parent) {
    const node = document.createElementNS(SVG, name);
    for (const key in attributes) node.setAttribute(key, attributes[key]);
    if (parent) parent.appendChild(node);
    return node;
  }
  function html(name, text, parent, className) {
    const node = document.createElement(name);
    if (text !== undefined && text !== null) node.textContent = text;
    if (className) node.className = className;
    if (parent) parent.appendChild(node);
    return node;
  }
  // Four significant digits, as the command line prints (util/human_units).
  function fmt(value) {
    if (value === null || value === undefined || !isFinite(value)) return "\u2014";
    if (value === 0) return "0";
    const digits = Math.abs(value) >= 1e5 || Math.abs(value) < 1e-3;
    return digits ? value.toExponential(3) : String(Number(value.toPrecision(4)));
  }
  function inUnit(si, unit) { return fmt(si / unit.si) + " " + unit.name; }
  // Round tick steps (1, 2, 5 times a power of ten) over [lo, hi].
  function ticks(lo, hi, count) {
    if (!(hi > lo)) return [lo];
    const raw = (hi - lo) / count;
    const power = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map(m => m * power).find(s => s >= raw);
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
      out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return out;
  }
  function extent(arrays, pad) {
    let lo = Infinity, hi = -Infinity;
    for (const a of arrays) for (const v of a) if (isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) { lo -= 0.5 * Math.max(1e-9, Math.abs(lo)); hi += 0.5 * Math.max(1e-9, Math.abs(hi)); }
    const margin = (hi - lo) * (pad || 0);
    return [lo - margin, hi + margin];
  }

  // Axes with ticks, grid and labels in a plot area; returns the mapping of data to pixels.
  function axes(svg, box, xRange, yRange, xLabel, yLabel) {
    const sx = v => box.x + (v - xRange[0]) / (xRange[1] - xRange[0]) * box.w;
    const sy = v => box.y + box.h - (v - yRange[0]) / (yRange[1] - yRange[0]) * box.h;
    const grid = el("g", { class: "grid" }, svg);
    const axis = el("g", { class: "axis" }, svg);
    for (const v of ticks(xRange[0], xRange[1], 6)) {
      el("line", { x1: sx(v), x2: sx(v), y1: box.y, y2: box.y + box.h }, grid);
      el("line", { x1: sx(v), x2: sx(v), y1: box.y + box.h, y2: box.y + box.h + 4 }, axis);
      el("text", { x: sx(v), y: box.y + box.h + 16, "text-anchor": "middle" }, axis).textContent = fmt(v);
    }
    for (const v of ticks(yRange[0], yRange[1], 5)) {
      el("line", { x1: box.x, x2: box.x + box.w, y1: sy(v), y2: sy(v) }, grid);
      el("line", { x1: box.x - 4, x2: box.x, y1: sy(v), y2: sy(v) }, axis);
      el("text", { x: box.x - 6, y: sy(v) + 4, "text-anchor": "end" }, axis).textContent = fmt(v);
    }
    el("rect", { x: box.x, y: box.y, width: box.w, height: box.h, fill: "none", stroke: "#888" }, axis);
    el("text", { class: "axis-label", x: box.x + box.w / 2, y: box.y + box.h + 34, "text-anchor": "middle" }, svg).textContent = xLabel;
    el("text", { class: "axis-label", x: 14, y: box.y + box.h / 2, "text-anchor": "middle",
                 transform: "rotate(-90 14 " + (box.y + box.h / 2) + ")" }, svg).textContent = yLabel;
    return { sx: sx, sy: sy };
  }
  function polyline(points, attributes, parent) {
    const node = el("polyline", attributes, parent);
    node.setAttribute("points", points.map(p => p[0].toFixed(2) + "," + p[1].toFixed(2)).join(" "));
    return node;
  }

  // A line chart of several series against one x; cursor(x) moves its vertical marker.
  function lineChart(parent, spec) {
    const width = 520, height = 240;
    const svg = el("svg", { viewBox: "0 0 " + width + " " + height, class: "line-chart" });
    parent.appendChild(svg);
    const box = { x: 62, y: 22, w: width - 80, h: height - 66 };
    const xRange = extent([spec.x]);
    const yRange = extent(spec.series.map(s => s.y), 0.05);
    const map = axes(svg, box, xRange, yRange, spec.xLabel, spec.yLabel);
    spec.series.forEach((s, i) => {
      const pts = spec.x.map((x, k) => [map.sx(x), map.sy(s.y[k])]);
      polyline(pts, { class: "series", stroke: COLOURS[i % COLOURS.length] }, svg);
      const legend = el("g", { class: "legend" }, svg);
      const lx = box.x + 8 + i * 110;
      el("line", { x1: lx, x2: lx + 16, y1: 12, y2: 12, stroke: COLOURS[i % COLOURS.length], "stroke-width": 2 }, legend);
      el("text", { x: lx + 20, y: 16 }, legend).textContent = s.name;
    });
    const marker = el("line", { class: "cursor", y1: box.y, y2: box.y + box.h, stroke: "#d55e00", "stroke-dasharray": "3 3" }, svg);
    return {
      cursor: function (x) {
        const px = map.sx(Math.min(Math.max(x, xRange[0]), xRange[1]));
        marker.setAttribute("x1", px);
        marker.setAttribute("x2", px);
      }
    };
  }

  // ---- the trajectory at any time: linear between the samples ----
  function sampler(trajectory) {
    const t = trajectory.t;
    return function (time, name) {
      const v = trajectory[name];
      if (time <= t[0]) return v[0];
      const last = t.length - 1;
      if (time >= t[last]) return v[last];
      let lo = 0, hi = last;
      while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (t[mid] <= time) lo = mid; else hi = mid; }
      const span = t[hi] - t[lo];
      const w = span > 0 ? (time - t[lo]) / span : 1;
      return v[lo] + w * (v[hi] - v[lo]);
    };
  }

  // ---- page state ----
  const units = data.units;
  let selected = null;         // index into data.solutions
  let scene = null;            // the animation of the selected solution
  let charts = [];
  let time = 0, playing = false, lastFrame = null;

  const playButton = document.getElementById("play");
  const slider = document.getElementById("time");
  const speedSelect = document.getElementById("speed");
  const axisSelect = document.getElementById("axis");

  document.getElementById("title").textContent = "stsopt report: " + (data.title || "");
  document.title = "stsopt report: " + (data.title || "");
  const kindText = { solve: "a solve", pareto: "a Pareto sweep", plan: "a bay plan" }[data.kind] || data.kind;
  document.getElementById("subtitle").textContent = "The output of " + kindText +
    (data.solutions.length ? "; " + data.solutions.length + " solution(s) saved" : "") + ".";

  // ---- the front ----
  let frontPoints = [];
  function drawFront() {
    const front = data.front;
    if (!front || !front.points.length) return;
    document.getElementById("front-section").hidden = false;
    const isPlan = data.kind === "plan";
    document.getElementById("front-heading").textContent = isPlan ? "The bay per alpha: energy per move against rate" : "Pareto front";
    document.getElementById("front-hint").textContent = isPlan
      ? "Each point is one alpha; click it to show its legs."
      : "Each point is one alpha; hover for its numbers. Ringed points have a saved solution: click one to animate it.";
    const width = 720, height = 360;
    const svg = el("svg", { viewBox: "0 0 " + width + " " + height, id: "front-svg" });
    document.getElementById("front").appendChild(svg);
    const box = { x: 70, y: 16, w: width - 96, h: height - 62 };
    const xs = front.points.map(p => p.x / front.x_unit.si);
    const ys = front.points.map(p => p.y / front.y_unit.si);
    const xRange = extent([xs], 0.06), yRange = extent([ys], 0.08);
    const map = axes(svg, box, xRange, yRange, front.x_label + " [" + front.x_unit.name + "]",
                     front.y_label + " [" + front.y_unit.name + "]");
    const order = front.points.map((p, i) => i).sort((a, b) => xs[a] - xs[b]);
    polyline(order.map(i => [map.sx(xs[i]), map.sy(ys[i])]), { class: "series", stroke: "#999" }, svg);
    const tooltip = document.getElementById("tooltip");
    front.points.forEach((p, i) => {
      const saved = p.solution !== null && p.solution !== undefined;
      const circle = el("circle", {
        class: "front-point" + (saved ? " saved" : "") + (p.dominated ? " dominated" : ""),
        cx: map.sx(xs[i]), cy: map.sy(ys[i]), r: saved ? 6 : 4,
        fill: saved ? COLOURS[p.solution % COLOURS.length] : "#bbb", "data-alpha": p.alpha
      }, svg);
      circle.addEventListener("mouseenter", function (event) {
        const lines = ["alpha = " + fmt(p.alpha)];
        if (isPlan) {
          lines.push("rate: " + fmt(p.x) + " moves/h");
          lines.push("energy per move: " + inUnit(p.y, front.y_unit));
          lines.push("bay time: " + fmt(p.time_s) + " s, energy " + inUnit(p.energy_J, front.y_unit));
        } else {
          lines.push("time t_f: " + fmt(p.time_s) + " s");
          lines.push("energy E: " + inUnit(p.energy_J, front.y_unit));
          lines.push(saved ? "click to show this solution" : "solution not saved");
        }
        tooltip.textContent = lines.join("\n");
        tooltip.hidden = false;
        tooltip.style.left = (event.clientX + 12) + "px";
        tooltip.style.top = (event.clientY + 12) + "px";
      });
      circle.addEventListener("mouseleave", function () { tooltip.hidden = true; });
      circle.addEventListener("click", function () {
        if (isPlan) selectPlanAlpha(p.alpha);
        else if (saved) selectSolution(p.solution);
      });
      frontPoints.push(circle);
    });
  }
  function markFront(predicate) {
    frontPoints.forEach((c, i) => c.classList.toggle("selected", predicate(data.front.points[i])));
  }

  // ---- a plan's legs ----
  // The legs of one alpha, with its totals when every leg converged.
  function selectPlanAlpha(alpha) {
    markFront(p => p.alpha === alpha);
    const plan = data.plan;
    document.getElementById("plan-section").hidden = false;
    document.getElementById("plan-alpha").textContent = "at alpha = " + fmt(alpha);
    const totals = plan.totals.find(t => t.alpha === alpha);
    const totalsBox = document.getElementById("plan-totals");
    totalsBox.textContent = !totals ? "" : !totals.complete
      ? totals.legs + " legs, only " + totals.converged + " converged: no totals"
      : (totals.legs + " legs, " + totals.converged + " converged, " +
      totals.verified + " verified; bay time " + fmt(totals.time_s) + " s, " +
      fmt(totals.moves_per_hour) + " moves/h, " + inUnit(totals.energy_per_move_J, units.energy) +
      " per move, peak " + inUnit(totals.peak_power_W, units.power));
    const table = document.getElementById("legs");
    table.textContent = "";
    const columns = [["move", "move", "text"], ["leg", "leg", "text"], ["box", "box", "text"],
                     ["from", "from", "text"], ["to", "to", "text"], ["status", "status", "text"],
                     ["verified", "verified", "text"], ["time_s", "time [s]", null, { si: 1 }],
                     ["energy_J", "energy [" + units.energy.name + "]", null, units.energy],
                     ["peak_power_W", "peak [" + units.power.name + "]", null, units.power]];
    const head = html("tr", null, html("thead", null, table));
    for (const c of columns) html("th", c[1], head, c[2]);
    const body = html("tbody", null, table);
    for (const leg of plan.legs.filter(l => l.alpha === alpha)) {
      const row = html("tr", null, body);
      for (const c of columns) {
        const v = leg[c[0]];
        html("td", v === undefined ? "\u2014" : (c[3] ? fmt(v / c[3].si) : String(v)), row, c[2]);
      }
    }
  }

  // ---- the verdict ----
  function drawVerdict(solution) {
    const box = document.getElementById("verdict");
    box.textContent = "";
    const v = solution.verification;
    if (!v) {
      box.className = "verdict unknown";
      html("strong", "Not verified: the verification was not run (--no-verify).", box);
      return;
    }
    box.className = "verdict " + (v.verified ? "verified" : "not-verified");
    html("strong", v.verified ? "Verified" : "NOT verified", box);
    if (v.reason) html("span", ": " + v.reason, box);
    if (v.decided_by) html("span", " (decided by the " + v.decided_by.replace(/_/g, " ") + ")", box);
    const replay = v.drive_replay && v.drive_replay.end_error ? v.drive_replay : v.open_loop;
    if (!replay || !replay.end_error) return;
    const e = replay.end_error;
    const mm = x => x === undefined ? "\u2014" : fmt(x * 1e3);
    const lines = [
      "end errors of the " + (replay === v.drive_replay ? "drive" : "open-loop") + " replay: position " +
        mm(e.position) + " mm, speed " + mm(e.speed) + " mm/s, depth " + mm(e.depth) +
        " mm, rope " + mm(e.rope) + " mm, sway " + mm(e.sway) + " mrad"];
    if (replay.clearance)
      lines.push("clearance: at least " + mm(replay.clearance.min) + " mm above the stacks (at x = " +
                 fmt(replay.clearance.x) + " m, t = " + fmt(replay.clearance.t) + " s)");
    for (const line of lines) html("div", line, box);
  }

  // ---- the animation ----
  function buildScene(solution) {
    const holder = document.getElementById("scene");
    holder.textContent = "";
    const s = solution.scene, traj = solution.trajectory, h = s.rail_height;
    const half = s.container ? s.container.width / 2 : 0;
    const trolleyX = traj.x_p.map((x, i) => x - traj.l[i] * Math.sin(traj.theta[i]));
    let lo = Math.min(s.start.x, s.end.x), hi = Math.max(s.start.x, s.end.x);
    traj.x_p.forEach((x, i) => { lo = Math.min(lo, x - half, trolleyX[i]); hi = Math.max(hi, x + half, trolleyX[i]); });
    for (const st of s.stacks) { lo = Math.min(lo, st[0]); hi = Math.max(hi, st[1]); }
    const span = Math.max(hi - lo, h);
    const trolleyW = Math.max(0.05 * span, 1.2 * 2 * half), trolleyH = 0.03 * span;
    const margin = 0.05 * span + trolleyW / 2;
    const world = { x0: lo - margin, x1: hi + margin, y0: -0.03 * span, y1: h + trolleyH + 0.05 * span };
    const width = 900, height = Math.max(260, Math.min(520, width * (world.y1 - world.y0) / (world.x1 - world.x0)));
    const svg = el("svg", { viewBox: "0 0 " + width + " " + height, id: "scene-svg" });
    holder.appendChild(svg);
    const box = { x: 56, y: 10, w: width - 70, h: height - 52 };
    const map = axes(svg, box, [world.x0, world.x1], [world.y0, world.y1], "position x [m]", "height [m]");
    const px = map.sx, py = map.sy, scale = box.w / (world.x1 - world.x0);
    const scaleY = box.h / (world.y1 - world.y0);
    el("line", { x1: px(world.x0), x2: px(world.x1), y1: py(0), y2: py(0), stroke: "#6b4f2a", "stroke-width": 3 }, svg);
    for (const st of s.stacks)
      el("rect", { class: "stack", x: px(st[0]), y: py(st[2]), width: (st[1] - st[0]) * scale,
                   height: st[2] * scaleY, fill: "#c9c9c9", stroke: "#7a7a7a" }, svg);
    if (s.container) {
      // The step profile the payload point has to clear: every stack widened by w/2.
      const steps = [[world.x0, 0]];
      for (const st of s.footprint_stacks) {
        const last = steps[steps.length - 1][0];
        if (st[0] > last) { steps.push([last, 0]); steps.push([st[0], 0]); }
        steps.push([st[0], st[2]]); steps.push([st[1], st[2]]);
      }
      steps.push([steps[steps.length - 1][0], 0]); steps.push([world.x1, 0]);
      polyline(steps.map(p => [px(p[0]), py(p[1])]), { fill: "none", stroke: "#7a7a7a", "stroke-dasharray": "4 3" }, svg);
    }
    el("line", { x1: px(world.x0), x2: px(world.x1), y1: py(h), y2: py(h), stroke: "#333", "stroke-width": 4 }, svg);
    polyline(traj.x_p.map((x, i) => [px(x), py(h - traj.y_p[i])]), { fill: "none", stroke: "#0072B2", "stroke-opacity": 0.35, "stroke-dasharray": "2 2" }, svg);
    const done = el("polyline", { id: "path-done", fill: "none", stroke: "#0072B2", "stroke-width": 1.5 }, svg);
    const rope = el("line", { id: "rope", stroke: "#000", "stroke-width": 1.5 }, svg);
    const trolley = el("rect", { id: "trolley", width: trolleyW * scale, height: trolleyH * scaleY,
                                 fill: "#0072B2", stroke: "#003f63" }, svg);
    // The container drawn once at the origin and moved by its transform.
    const payload = el("g", { id: "container" }, svg);
    if (s.container)
      el("rect", { x: -half * scale, y: -s.container.height * scaleY, width: 2 * half * scale,
                   height: s.container.height * scaleY, fill: "#E69F00", "fill-opacity": 0.85, stroke: "#7a5200" }, payload);
    else el("circle", { r: 6, fill: "#E69F00", stroke: "#7a5200" }, payload);
    const at = sampler(traj);
    return {
      finalTime: traj.t[traj.t.length - 1],
      at: at,
      draw: function (t) {
        const x = at(t, "x_p"), y = h - at(t, "y_p"), l = at(t, "l"), theta = at(t, "theta");
        const xt = x - l * Math.sin(theta);
        trolley.setAttribute("x", px(xt) - trolleyW * scale / 2);
        trolley.setAttribute("y", py(h + trolleyH));
        rope.setAttribute("x1", px(xt)); rope.setAttribute("y1", py(h));
        rope.setAttribute("x2", px(x)); rope.setAttribute("y2", py(y));
        payload.setAttribute("transform", "translate(" + px(x).toFixed(2) + "," + py(y).toFixed(2) + ")");
        const pts = [];
        for (let i = 0; i < traj.t.length && traj.t[i] <= t; ++i) pts.push(px(traj.x_p[i]).toFixed(2) + "," + py(h - traj.y_p[i]).toFixed(2));
        pts.push(px(x).toFixed(2) + "," + py(y).toFixed(2));
        done.setAttribute("points", pts.join(" "));
        return { x: x, theta: theta };
      }
    };
  }

  // ---- the charts ----
  function drawCharts(solution) {
    const holder = document.getElementById("charts");
    holder.textContent = "";
    const traj = solution.trajectory, axis = axisSelect.value;
    const x = traj[axis];
    const scaled = (name, unit) => traj[name].map(v => v / unit.si);
    const m = { name: "m", si: 1 }, ms = { name: "m/s", si: 1 }, rad = { name: "rad", si: 1 };
    const specs = [
      { yLabel: "positions [m]", series: (axis === "t" ? [["x_p", "x_p"]] : []).concat([["y_p", "depth y_p"], ["l", "rope l"]]), unit: m },
      { yLabel: "sway [rad]", series: [["theta", "sway \u03b8"]], unit: rad },
      { yLabel: "speeds [m/s]", series: [["dx_p", "dx_p/dt"], ["trolley_speed", "trolley dx_T/dt"], ["dl", "rope dl/dt"]], unit: ms },
      { yLabel: "inputs [" + units.force.name + "]", series: [["F_T", "trolley F_T"], ["F_H", "hoist F_H"]], unit: units.force },
      { yLabel: "power [" + units.power.name + "]", series: [["P_T", "trolley P_T"], ["P_H", "hoist P_H"], ["P_grid", "grid P_grid"]], unit: units.power },
      { yLabel: "energy [" + units.energy.name + "]", series: [["E_T", "trolley E_T"], ["E_H", "hoist E_H"]], unit: units.energy }
    ];
    charts = [];
    for (const spec of specs) {
      const series = spec.series.filter(s => traj[s[0]]).map(s => ({ name: s[1], y: scaled(s[0], spec.unit) }));
      if (!series.length) continue;
      const cell = html("div", null, holder, "chart");
      charts.push(lineChart(cell, { x: x, series: series, yLabel: spec.yLabel,
                                    xLabel: axis === "t" ? "time t [s]" : "payload position x_p [m]" }));
    }
    holder.style.display = "grid";
    holder.style.gridTemplateColumns = "repeat(auto-fill, minmax(420px, 1fr))";
    holder.style.gap = "8px";
  }

  function show(t) {
    if (!scene) return;
    time = Math.min(Math.max(t, 0), scene.finalTime);
    const state = scene.draw(time);
    const cursor = axisSelect.value === "t" ? time : state.x;
    for (const c of charts) c.cursor(cursor);
    slider.value = String(Math.round(1000 * time / scene.finalTime));
    document.getElementById("time-label").textContent =
      "t = " + time.toFixed(2) + " s of " + scene.finalTime.toFixed(2) + " s";
  }

  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) {
      const next = time + (now - lastFrame) / 1000 * Number(speedSelect.value);
      show(next);
      if (next >= scene.finalTime) { setPlaying(false); return; }
    }
    lastFrame = now;
    requestAnimationFrame(frame);
  }
  function setPlaying(on) {
    playing = on && scene !== null;
    playButton.textContent = playing ? "Pause" : "Play";
    lastFrame = null;
    if (playing) {
      if (time >= scene.finalTime) show(0);
      requestAnimationFrame(frame);
    }
  }

  function selectSolution(index) {
    selected = index;
    const solution = data.solutions[index];
    document.getElementById("solution-section").hidden = false;
    document.getElementById("no-solution").hidden = true;
    document.getElementById("solution-heading").textContent = "Solution at alpha = " + fmt(solution.alpha) +
      ": t_f = " + fmt(solution.final_time) + " s, E = " + inUnit(solution.energy_total, units.energy) +
      (solution.directory !== "." ? " (" + solution.directory + "/)" : "");
    if (data.front) markFront(p => p.solution === index);
    drawVerdict(solution);
    scene = buildScene(solution);
    drawCharts(solution);
    setPlaying(false);
    show(0);
  }

  playButton.addEventListener("click", () => setPlaying(!playing));
  slider.addEventListener("input", () => { setPlaying(false); show(Number(slider.value) / 1000 * (scene ? scene.finalTime : 0)); });
  axisSelect.addEventListener("change", () => { if (selected !== null) { drawCharts(data.solutions[selected]); show(time); } });

  drawFront();
  if (data.solutions.length) {
    // The middle saved solution first (a sweep's alpha = 0.5 among 0.1, 0.5, 0.9).
    selectSolution(Math.floor((data.solutions.length - 1) / 2));
  } else {
    const note = document.getElementById("no-solution");
    note.hidden = false;
    note.textContent = data.kind === "plan"
      ? "A bay plan keeps no leg's trajectory, so there is nothing to animate; solve a leg with stsopt solve for that."
      : "No solution was saved in this folder.";
    // A plan's first alpha with every leg converged, else its first alpha.
    if (data.kind === "plan" && data.plan.totals.length)
      selectPlanAlpha(data.front.points.length ? data.front.points[0].alpha : data.plan.totals[0].alpha);
  }
  // For tests and the curious: what is shown.
  window.stsoptReport = { data: data, selected: () => selected, time: () => time, playing: () => playing };
})();
