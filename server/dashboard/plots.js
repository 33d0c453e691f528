// dpcap dashboard: Plotly figures (data and layout) from the API's documents. Pure functions,
// no DOM: app.js places them. Units are in every axis title.
"use strict";

const DpPlots = (() => {
  const KN = 1852 / 3600; // m/s per knot
  const COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
  const FONT = { family: "system-ui, 'DejaVu Sans', sans-serif", size: 14 };
  const ROW_PX = 210;

  function baseLayout(title, extra) {
    return Object.assign(
      {
        title: { text: title, x: 0, xanchor: "left", font: { size: 17 } },
        font: FONT,
        margin: { l: 80, r: 30, t: 50, b: 55 },
        legend: { orientation: "h", y: -0.12 },
        hovermode: "x unified",
        paper_bgcolor: "#fff",
        plot_bgcolor: "#fff",
      },
      extra
    );
  }

  const axis = (title, extra) =>
    Object.assign({ title: { text: title }, gridcolor: "#e5e5e5", zerolinecolor: "#999", automargin: true }, extra);

  // ---- the polar (the paper's Figure 8)

  // Every thruster either on the centre line or with a twin mirrored in y: then the polar from
  // 180 to 360 deg is the mirror image of 0 to 180 deg. (Areas are given per side and the hull's
  // loads are symmetric in the model, so the thrusters decide.)
  function isSymmetric(vessel) {
    const same = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
    const twin = (t, u) =>
      u.kind === t.kind && same(u.x, t.x) && same(u.y, -t.y) && same(u.diameter, t.diameter) &&
      same(u.max_thrust, t.max_thrust) && JSON.stringify(u.motor) === JSON.stringify(t.motor);
    return vessel.thrusters.every((t) => same(t.y, 0) || vessel.thrusters.some((u) => twin(t, u)));
  }

  // Directions that span 0 to 180 deg (and nothing beyond).
  function coversHalf(directions) {
    return directions.length > 1 && directions.every((d) => d >= 0 && d <= 180) &&
      Math.min(...directions) <= 10 && Math.max(...directions) >= 170;
  }

  // The computed points first (so they read back as the API's), then, when mirrored, the
  // reflections 360 - d, then the first point again at 360 deg to close the curve.
  function polarPoints(directions, values, mirror) {
    const theta = directions.slice();
    const r = values.slice();
    if (mirror) {
      for (let i = directions.length - 1; i >= 0; i--) {
        const d = directions[i];
        if (d > 0 && d < 180) {
          theta.push(360 - d);
          r.push(values[i]);
        }
      }
    }
    const full = mirror || (directions.length > 2 && Math.max(...directions) - Math.min(...directions) >= 300);
    if (full && directions[0] === 0) {
      theta.push(360);
      r.push(values[0]);
    }
    return { theta, r };
  }

  function polarTrace(name, directions, values, mirror, color, dash) {
    const { theta, r } = polarPoints(directions, values, mirror);
    return {
      type: "scatterpolar",
      name,
      theta,
      r,
      mode: "lines+markers",
      connectgaps: false,
      line: { color, width: 2.5, dash: dash || "solid" },
      marker: { size: 6 },
      hovertemplate: "%{theta:.0f}°: %{r:.2f} kn<extra>" + name + "</extra>",
    };
  }

  // `other`: {label, static_limit_kn, dynamic_limit_kn} of a second job over the same directions.
  function polarFigure(polar, mirror, other) {
    const d = polar.directions_deg;
    const data = [
      polarTrace("static limit", d, polar.static_limit_kn, mirror, COLORS[0]),
      polarTrace("dynamic limit", d, polar.dynamic_limit_kn, mirror, COLORS[1]),
    ];
    if (other) {
      data.push(polarTrace(`static, ${other.label}`, d, other.static_limit_kn, mirror, COLORS[0], "dot"));
      data.push(polarTrace(`dynamic, ${other.label}`, d, other.dynamic_limit_kn, mirror, COLORS[1], "dot"));
    }
    // the standard's answer for the same vessel and directions, when it has the Level 1 data
    if (polar.level1) {
      data.push(polarTrace(`DNV-ST-0111 Level 1 (${polar.level1.edition}, intact)`, d,
        polar.level1.limit_wind_kn, mirror, COLORS[2], "dash"));
    }
    const layout = baseLayout("Limit mean wind speed per wind direction (kn)", {
      hovermode: "closest",
      legend: { orientation: "h", y: -0.08 },
      margin: { l: 50, r: 50, t: 60, b: 40 },
      polar: {
        angularaxis: { rotation: 90, direction: "clockwise", dtick: 30, ticksuffix: "°" },
        // the unit on every tick: an axis title would sit on the ticks of a polar
        radialaxis: { angle: 90, tickangle: 90, ticksuffix: " kn", rangemode: "tozero" },
      },
    });
    return { data, layout };
  }

  // ---- DNV-ST-0111 Level 1: the DP-number polar and the limiting-wind polar

  // One curve over a whole compass of directions (closed at 360 deg when it starts at 0).
  function compassTrace(name, directions, values, unit, digits, color, dash) {
    const { theta, r } = polarPoints(directions, values, false);
    return {
      type: "scatterpolar",
      name,
      theta,
      r,
      mode: "lines+markers",
      line: { color, width: 2.5, dash: dash || "solid" },
      marker: { size: 5 },
      hovertemplate: `%{theta:.0f}°: %{r:.${digits}f}${unit}<extra>${name}</extra>`,
    };
  }

  function compassLayout(title, radial) {
    return baseLayout(title, {
      hovermode: "closest",
      legend: { orientation: "h", y: -0.08 },
      margin: { l: 50, r: 50, t: 60, b: 40 },
      polar: {
        angularaxis: { rotation: 90, direction: "clockwise", dtick: 30, ticksuffix: "°" },
        radialaxis: Object.assign({ angle: 90, tickangle: 90, rangemode: "tozero" }, radial),
      },
    });
  }

  // An operability variant's workable share per heading (percent), intact and in the worst case.
  function variantShares(headings, o) {
    const percent = (c) => c.per_heading.map((x) => 100 * x);
    const data = [compassTrace("intact", headings, percent(o.intact), " %", 1, COLORS[0])];
    if (o.worst_case) data.push(compassTrace("worst case", headings, percent(o.worst_case), " %", 1, COLORS[3], "dash"));
    return { data, layout: compassLayout("Workable share per heading (%)", { ticksuffix: " %", range: [0, 100] }) };
  }

  // The cases of a Level 1 report: intact, each redundancy group lost, the combined worst case.
  function level1Cases(report) {
    const cases = [{ name: "intact", dp: report.intact.dp_number, wind: report.intact.limit_wind_mps, color: COLORS[0] }];
    report.failures.forEach((f, i) => cases.push({
      name: `${f.group} lost`, dp: f.dp_number, wind: f.limit_wind_mps, color: COLORS[(i + 2) % COLORS.length], dash: "dot",
    }));
    if (report.worst_case) {
      cases.push({ name: "worst case", dp: report.worst_case.dp_number, wind: report.worst_case.limit_wind_mps, color: COLORS[3] });
    }
    return cases;
  }

  // {numbers, wind}: Plotly figures of the DP numbers and the limiting wind speeds per direction.
  // The DP-number rings go to Table 2-1's last row where the report has the table (`environment`;
  // a study's variant has not), else from zero to the largest number drawn.
  function level1Figures(report) {
    const d = report.directions_deg;
    const cases = level1Cases(report);
    const rings = report.environment
      ? { range: [0, Math.max(...report.environment.map((e) => e.dp_number))], dtick: 1 }
      : { rangemode: "tozero", dtick: 1 };
    return {
      numbers: {
        data: cases.map((c) => compassTrace(c.name, d, c.dp, "", 0, c.color, c.dash)),
        layout: compassLayout(`DP number per environment direction (${report.notation})`, rings),
      },
      wind: {
        data: cases.map((c) => compassTrace(c.name, d, c.wind, " m/s", 1, c.color, c.dash)),
        layout: compassLayout("Limiting wind speed per environment direction (m/s)", { ticksuffix: " m/s" }),
      },
    };
  }

  // {numbers, wind}: a Level 3 study's polars beside Level 1 on the same directions. l3:
  // {directions_deg, intact: {dp, wind}, worst: {dp, wind}|null} with nulls for directions not
  // searched yet; l1: the job's `level1` (intact), or null.
  function level3Figures(l3, l1, notation) {
    const d = l3.directions_deg;
    const cases = [{ name: "Level 3 intact", dp: l3.intact.dp, wind: l3.intact.wind, color: COLORS[0] }];
    if (l3.worst) cases.push({ name: "Level 3 worst case", dp: l3.worst.dp, wind: l3.worst.wind, color: COLORS[3] });
    if (l1) cases.push({ name: "Level 1 intact", dp: l1.dp_number, wind: l1.limit_wind_mps, color: COLORS[0], dash: "dash" });
    return {
      numbers: {
        data: cases.map((c) => compassTrace(c.name, d, c.dp, "", 0, c.color, c.dash)),
        layout: compassLayout(`DP number per environment direction (${notation})`, { rangemode: "tozero", dtick: 1 }),
      },
      wind: {
        data: cases.map((c) => compassTrace(c.name, d, c.wind, " m/s", 1, c.color, c.dash)),
        layout: compassLayout("Limiting wind speed per environment direction (m/s)", { ticksuffix: " m/s" }),
      },
    };
  }

  // {rose, months}: an operability answer's workable share per heading (intact and worst case,
  // each at fixed headings) and the month x heading heat map of the worst case (intact without
  // failures); the caption credits the weather data's source.
  function operabilityFigures(doc) {
    const d = doc.headings_deg;
    const pct = (v) => v.map((x) => (x === null ? null : 100 * x));
    const credit = doc.credit ? `<br><sub>weather data: ${doc.credit}</sub>` : "";
    const cases = [{ name: "intact", share: doc.intact.workable_share, color: COLORS[0] }];
    if (doc.worst_case) cases.push({ name: "worst case", share: doc.worst_case.workable_share, color: COLORS[3] });
    const heat = doc.worst_case || doc.intact;
    const months = ["Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"];
    return {
      rose: {
        data: cases.map((c) => compassTrace(c.name, d, pct(c.share), " %", 1, c.color)),
        layout: compassLayout(`Workable share per heading (%)${credit}`, { range: [0, 100], ticksuffix: " %" }),
      },
      // a scatter without months (a built-in site) has no month map
      months: heat.by_month ? {
        data: [{
          type: "heatmap", x: d, y: months, z: months.map((_, m) => heat.by_month.map((h) => (h[m] === null ? null : 100 * h[m]))),
          zmin: 0, zmax: 100, colorscale: "Viridis", colorbar: { title: { text: "%" } },
          hovertemplate: "heading %{x}°, %{y}: %{z:.1f} %<extra></extra>",
        }],
        layout: baseLayout(`Workable share by month and heading, ${doc.worst_case ? "worst case" : "intact"} (%)${credit}`, {
          xaxis: { title: { text: "heading (deg)" }, dtick: 30 }, yaxis: { autorange: "reversed", dtick: 1 },
          margin: { l: 50, r: 20, t: 80, b: 50 },
        }),
      } : null,
    };
  }

  // ---- design studies

  // A variant's figure (the report's `figure`, that of its Pareto front and tornado): the mean
  // limiting wind over the directions, m/s, in the worst case where there is one, else intact
  // (Level 1, Level 2-Site); operability's best-heading workable share (worst case, else intact).
  function variantCapability(v) {
    const mean = (w) => (w.length ? w.reduce((a, b) => a + b, 0) / w.length : null);
    if (v.operability) return (v.operability.worst_case || v.operability.intact).best_heading;
    if (v.level2_site) {
      const l = v.level2_site;
      return mean(l.worst_case ? l.worst_case.limit_wind_mps : l.intact);
    }
    // Level 3's limiting winds read as Level 1's
    const levelled = v.level1 || v.level3;
    if (!levelled) return null;
    return mean((levelled.worst_case || levelled.intact).limit_wind_mps);
  }

  // {axis, heatmap, pareto, tornado}: a study's figures (null where the study has no such one):
  // the DP numbers against a one-axis study's value with the target's as dashed lines, the
  // capability over a two-axis grid with D in each cell, installed power against capability with
  // the Pareto front, and a tornado design's bars around the base.
  function studyFigures(doc) {
    const variants = doc.variants;
    const ok = variants.map((v, k) => [v, k]).filter(([v]) => variantCapability(v) !== null);
    const figures = { axis: null, heatmap: null, pareto: null, tornado: null };
    const [first, second] = doc.axes;
    // the figure's words: Level 1's unless the report names another objective's
    const level1 = !doc.objective || doc.objective === "level1";
    const label = level1 || !doc.figure ? "worst case's mean limiting wind (m/s)" : doc.figure.label;
    // by the axis's value: a refined least value's variants follow the grid's
    const along = doc.axes.length === 1 ? ok.slice().sort(([a], [b]) => a.values[first.path] - b.values[first.path]) : ok;
    if (doc.axes.length === 1 && !doc.tornado && !level1) {
      figures.axis = { data: [{ type: "scatter", mode: "lines+markers", name: label,
        x: along.map(([v]) => v.values[first.path]), y: along.map(([v]) => variantCapability(v)), line: { color: COLORS[0] } }],
      layout: baseLayout(`${doc.objective} against ${first.path}`, { xaxis: axis(first.path), yaxis: axis(label) }) };
    }
    if (doc.axes.length === 1 && !doc.tornado && level1) {
      const x = along.map(([v]) => v.values[first.path]);
      const letters = [["A", (n) => n.A], ["B", (n) => n.B], ["C", (n) => n.C], ["D", (n) => n.D]];
      const data = letters.map(([name, get], i) => ({
        type: "scatter", mode: "lines+markers", name, x, y: along.map(([v]) => get(v.level1.numbers)),
        line: { color: COLORS[i], shape: "hv" },
      }));
      if (doc.target) {
        letters.forEach(([name], i) => {
          const want = doc.target[name.toLowerCase()];
          if (want) data.push({ type: "scatter", mode: "lines", name: `target ${name} ≥ ${want}`, x: [Math.min(...first.values), Math.max(...first.values)],
            y: [want, want], line: { color: COLORS[i], dash: "dash", width: 1 } });
        });
      }
      figures.axis = { data, layout: baseLayout(`DP numbers against ${first.path}`, {
        xaxis: axis(first.path), yaxis: axis("DP number", { dtick: 1, rangemode: "tozero" }) }) };
    }
    if (doc.axes.length === 2 && !doc.tornado) {
      const at = (v) => [first.values.indexOf(v.values[first.path]), second.values.indexOf(v.values[second.path])];
      const z = second.values.map(() => first.values.map(() => null));
      const text = second.values.map(() => first.values.map(() => ""));
      variants.forEach((v) => {
        const [i, j] = at(v);
        if (i < 0 || j < 0) return;
        z[j][i] = variantCapability(v);
        text[j][i] = v.level1 ? `D ${v.level1.numbers.D === null ? "NA" : v.level1.numbers.D}` : "failed";
      });
      figures.heatmap = { data: [{ type: "heatmap", x: first.values, y: second.values, z, text, texttemplate: "%{text}",
        colorscale: "Viridis", colorbar: { title: { text: "m/s" } },
        hovertemplate: `${first.path} %{x}<br>${second.path} %{y}<br>%{z:.2f} m/s, %{text}<extra></extra>` }],
      layout: baseLayout("Worst case's mean limiting wind (m/s) and D", { xaxis: axis(first.path), yaxis: axis(second.path), hovermode: "closest" }) };
    }
    const point = (k) => [variants[k].installed_power_kw, variantCapability(variants[k])];
    const front = doc.pareto.map(point);
    figures.pareto = { data: [
      { type: "scatter", mode: "markers", name: "variants", x: ok.map(([, k]) => point(k)[0]), y: ok.map(([, k]) => point(k)[1]),
        customdata: ok.map(([, k]) => k), marker: { color: "#999", size: 7 }, hovertemplate: "variant %{customdata}: %{x} kW, %{y:.2f} m/s<extra></extra>" },
      { type: "scatter", mode: "lines+markers", name: "Pareto front", x: front.map((p) => p[0]), y: front.map((p) => p[1]),
        customdata: doc.pareto, marker: { color: COLORS[3], size: 9 }, line: { color: COLORS[3] },
        hovertemplate: "variant %{customdata}: %{x} kW, %{y:.2f} m/s<extra></extra>" }],
    layout: baseLayout("Installed thruster power against capability", { hovermode: "closest",
      xaxis: axis("installed thruster power (kW)"), yaxis: axis(label) }) };
    if (doc.tornado) {
      const t = doc.tornado;
      const bars = t.bars.slice().reverse();
      const base = t.base_mps;
      const side = (name, get, value, color) => ({ type: "bar", orientation: "h", name, base,
        y: bars.map((b) => b.path), x: bars.map((b) => (get(b) === null ? null : get(b) - base)),
        text: bars.map((b) => `${value(b)}`), textposition: "outside", marker: { color },
        hovertemplate: "%{y} at %{text}: %{base:.2f} %{x:+.2f} m/s<extra></extra>" });
      figures.tornado = { data: [side("least value", (b) => b.low_mps, (b) => b.low_value, COLORS[0]),
        side("greatest value", (b) => b.high_mps, (b) => b.high_value, COLORS[1])],
      layout: baseLayout(`Sensitivity of the worst case's mean limiting wind (base ${base === null ? "–" : base.toFixed(2)} m/s)`, { barmode: "overlay", hovermode: "closest",
        xaxis: axis(label), yaxis: axis("", { automargin: true }), margin: { l: 220, r: 30, t: 50, b: 55 } }) };
    }
    return figures;
  }

  // Per heading the worst of the failure cases' utilisations: null where any of them cannot
  // produce the load's direction (no finite utilisation), or without failures.
  function worstUtilisation(doc) {
    if (!doc.failures.length) return null;
    return doc.headings_deg.map((_, k) => {
      const each = doc.failures.map((f) => f.headings[k].utilisation);
      return each.some((u) => u === null) ? null : Math.max(...each);
    });
  }

  // The thrust utilisation (%) per vessel heading at one weather state: intact, the worst
  // failure, with `each` every group lost (dotted), and the limit (dashed). Gaps: headings
  // where the thrusters cannot produce the load's direction at all.
  function utilisationFigure(doc, each) {
    const d = doc.headings_deg;
    const pct = (v) => v.map((x) => (x === null ? null : 100 * x));
    const total = (e) => pct(e.headings.map((h) => h.utilisation));
    const data = [compassTrace("intact", d, total(doc.intact), " %", 1, COLORS[0])];
    const worst = worstUtilisation(doc);
    if (worst) data.push(compassTrace("worst case", d, pct(worst), " %", 1, COLORS[3]));
    if (each) {
      doc.failures.forEach((f, i) => data.push(
        compassTrace(`${f.group} lost`, d, total(f), " %", 1, COLORS[(i + 4) % COLORS.length], "dot")));
    }
    data.push(compassTrace(`limit (${fmt1(100 * doc.utilisation_limit)} %)`, d, d.map(() => 100 * doc.utilisation_limit),
      " %", 0, "#777", "dash"));
    const w = doc.weather;
    const title = `Thrust utilisation per heading (%): wind ${w.wind_mps} m/s from ${w.wind_from_deg}°, ` +
      `Hs ${w.hs_m} m, Tp ${w.tp_s} s, current ${w.current_mps} m/s`;
    return { data, layout: compassLayout(title, { ticksuffix: " %" }) };
  }

  // The Level 2-Site limiting wind (m/s) per wind direction: intact and the worst case.
  function siteLimitsFigure(doc) {
    const d = doc.directions_deg;
    const data = [compassTrace("intact", d, doc.intact, " m/s", 2, COLORS[0])];
    if (doc.worst_case) data.push(compassTrace("worst case", d, doc.worst_case.limit_wind_mps, " m/s", 2, COLORS[3]));
    const o = doc.offsets;
    const title = `Limiting wind per wind direction at the site (m/s): ${doc.relation}, ` +
      `waves ${o.waves_deg}°, current ${o.current_deg}° off the wind`;
    return { data, layout: compassLayout(title, { range: [0, doc.strongest_wind_mps], ticksuffix: " m/s" }) };
  }

  // The weather-window curve at the best heading each hour: the share of start times that begin
  // a window (%) against its length (h), intact and the worst case, the waits in the hover.
  function windowCurveFigure(doc) {
    const best = doc.best_heading;
    const credit = doc.credit ? `<br><sub>weather data: ${doc.credit}</sub>` : "";
    const hours = (h) => (h === null ? "never" : `${h} h`);
    const curve = (name, windows, color) => ({
      type: "scatter", mode: "lines+markers", name, line: { color, width: 2.5 }, marker: { size: 7 }, cliponaxis: false,
      x: windows.map((w) => w.duration_h), y: windows.map((w) => 100 * w.start_share),
      customdata: windows.map((w) => [hours(w.p50_wait_h), hours(w.p90_wait_h)]),
      hovertemplate: `%{x} h windows: %{y:.1f} % of start times; wait P50 %{customdata[0]}, P90 %{customdata[1]}<extra>${name}</extra>`,
    });
    const data = [curve("intact", best.intact.window_curve, COLORS[0])];
    if (best.worst_case) data.push(curve("worst case", best.worst_case.window_curve, COLORS[3]));
    const ticks = best.intact.window_curve.map((w) => w.duration_h);
    return {
      data,
      layout: baseLayout(`Weather windows at the best heading: start share by window length (%)${credit}`, {
        hovermode: "closest",
        height: 440,
        // the log axis spreads the short windows, where the curve falls fastest
        xaxis: axis("window length (h)", { type: "log", tickvals: ticks, ticktext: ticks.map(String) }),
        yaxis: axis("start share (%)", { range: [0, 100] }),
        legend: { orientation: "h", y: -0.28 },
        margin: { l: 90, r: 30, t: 80, b: 90 },
      }),
    };
  }

  // A Level 3 case's footprint: the track within the position limit with the position at the
  // failure instant marked, and the deviations and thrusts over time with that instant drawn.
  // ctx: {vessel, limitM, headingLimitDeg, failure: {group, at_s}|null}
  function footprintFigures(series, ctx) {
    const t = channel(series, "t_s");
    const [x, y] = ["x_m", "y_m"].map((c) => channel(series, c));
    const f = ctx.failure;
    const path = pathFigure(series, ctx.vessel, { x: 0, y: 0, r: ctx.limitM, label: `${ctx.limitM} m` });
    path.layout.title.text = "Footprint: the track of midship within the position limit";
    // the hull would dwarf a track of metres
    path.data = path.data.filter((tr) => !tr.name.startsWith("waterline"));
    const at = f ? t.findIndex((v) => v >= f.at_s) : -1;
    if (at >= 0) {
      path.data.push({ type: "scatter", mode: "markers+text", x: [y[at]], y: [x[at]], name: `${f.group} lost (${fmt1(f.at_s)} s)`,
        text: ["failure"], textposition: "top right", marker: { symbol: "x", size: 14, color: "#d62728" } });
    }
    const instant = at >= 0 ? [{ type: "line", xref: "x", yref: "paper", x0: f.at_s, x1: f.at_s, y0: 0, y1: 1,
      line: { color: "#d62728", dash: "dot", width: 2 } }] : [];
    const deviations = stacked(`Deviations from the setpoint${f ? ` (dotted: ${f.group} lost at ${fmt1(f.at_s)} s)` : ""}`, [
      { title: "position (m)", traces: [line(t, channel(series, "position_error_m"), "position deviation", COLORS[0]),
        line([t[0], t[t.length - 1]], [ctx.limitM, ctx.limitM], `limit ${ctx.limitM} m`, "#777", { line: { color: "#777", dash: "dash", width: 1 } })] },
      { title: "heading (deg)", traces: [line(t, channel(series, "heading_error_deg"), "heading deviation", COLORS[2]),
        line([t[0], t[t.length - 1]], [ctx.headingLimitDeg, ctx.headingLimitDeg], `limit ±${ctx.headingLimitDeg} deg`, "#777", { line: { color: "#777", dash: "dash", width: 1 } }),
        line([t[0], t[t.length - 1]], [-ctx.headingLimitDeg, -ctx.headingLimitDeg], "", "#777", { showlegend: false, line: { color: "#777", dash: "dash", width: 1 } })] },
    ]);
    deviations.layout.shapes = instant;
    const thrust = {
      data: ctx.vessel.thrusters.map((th, k) => line(t, channel(series, `thrusters[${k}].thrust_n`), th.name, COLORS[k % 8])),
      layout: baseLayout("Thrust delivered per thruster", { height: 380, shapes: instant, xaxis: axis("time (s)"), yaxis: axis("thrust (N)") }),
    };
    return [
      { id: "plot-footprint", figure: path },
      { id: "plot-deviations", figure: deviations },
      { id: "plot-footprint-thrust", figure: thrust },
    ];
  }

  const fmt1 = (v) => (+v).toFixed(0);

  // ---- time series (the paper's Figures 4-14)

  function line(t, y, name, color, extra) {
    return Object.assign({ type: "scatter", mode: "lines", x: t, y, name, line: { color, width: 2 } }, extra);
  }

  // Rows of panels over one shared time axis: panels = [{title, traces}].
  function stacked(title, panels) {
    const layout = baseLayout(title, {
      height: 110 + ROW_PX * panels.length,
      grid: { rows: panels.length, columns: 1, subplots: panels.map((_, i) => [i ? `xy${i + 1}` : "xy"]) },
      xaxis: axis("time (s)"),
    });
    const data = [];
    panels.forEach((p, i) => {
      layout[i ? `yaxis${i + 1}` : "yaxis"] = axis(p.title);
      for (const tr of p.traces) data.push(Object.assign(tr, { xaxis: "x", yaxis: i ? `y${i + 1}` : "y" }));
    });
    return { data, layout };
  }

  function channel(series, name) {
    const c = series[name];
    if (!c) throw new Error(`the time series has no channel ${name}`);
    return c;
  }

  // requested (solid) against delivered (orange), one legend entry each
  function pairPanel(series, t, title, requested, delivered, first, names) {
    return {
      title,
      traces: [
        line(t, channel(series, requested), names[0], COLORS[0], { legendgroup: "a", showlegend: first }),
        line(t, channel(series, delivered), names[1], COLORS[1], { legendgroup: "b", showlegend: first }),
      ],
    };
  }

  function forces(series, t) {
    const rows = [
      ["surge force X (N)", "tau_r_x_n", "tau_d_x_n"],
      ["sway force Y (N)", "tau_r_y_n", "tau_d_y_n"],
      ["yaw moment N (N·m)", "tau_r_n_nm", "tau_d_n_nm"],
    ];
    const names = ["requested", "delivered"];
    return stacked(
      "Forces and moment: requested by the controller vs delivered by the thrusters",
      rows.map(([title, r, d], i) => pairPanel(series, t, title, r, d, i === 0, names))
    );
  }

  function azimuths(series, t, vessel) {
    const panels = [];
    vessel.thrusters.forEach((th, k) => {
      if (th.kind !== "azimuth") return;
      panels.push(pairPanel(series, t, `${th.name} (deg)`, `thrusters[${k}].azimuth_cmd_deg`,
        `thrusters[${k}].azimuth_deg`, panels.length === 0, ["commanded", "actual"]));
    });
    return panels.length ? stacked("Azimuth angles: commanded vs actual", panels) : null;
  }

  function thrusts(series, t, vessel) {
    const panels = vessel.thrusters.map((th, k) =>
      pairPanel(series, t, `${th.name} (N)`, `thrusters[${k}].thrust_cmd_n`, `thrusters[${k}].thrust_n`, k === 0,
        ["commanded", "delivered"]));
    return stacked("Thrust: commanded vs delivered", panels);
  }

  // DC motors (the tug): armature voltages against their limit. Speed-controlled electric drives
  // (full-scale vessels): each shaft's speed reference (dashed) and speed.
  function voltages(series, t, vessel) {
    if (!vessel.thrusters.every((th) => th.motor)) return shaftSpeeds(series, t, vessel);
    const data = vessel.thrusters.map((th, k) => line(t, channel(series, `thrusters[${k}].voltage_v`), th.name, COLORS[k % 8]));
    const limits = [...new Set(vessel.thrusters.map((th) => th.motor.voltage_limit))];
    const shapes = limits.flatMap((v) => [v, -v]).map((v) => ({
      type: "line", xref: "paper", x0: 0, x1: 1, y0: v, y1: v, line: { color: "#777", dash: "dash", width: 1 },
    }));
    const layout = baseLayout(`Motor voltages (dashed: the voltage limit, ±${limits.join(", ±")} V)`, {
      height: 380, shapes, xaxis: axis("time (s)"), yaxis: axis("armature voltage (V)"),
    });
    return { data, layout };
  }

  function shaftSpeeds(series, t, vessel) {
    const data = vessel.thrusters.flatMap((th, k) => {
      const ref = series[`thrusters[${k}].speed_ref_rad_s`] || [];
      const speed = line(t, channel(series, `thrusters[${k}].shaft_speed_rad_s`), th.name, COLORS[k % 8]);
      if (!ref.length) return [speed];
      return [speed, line(t, ref, `${th.name} reference`, COLORS[k % 8], { line: { color: COLORS[k % 8], dash: "dash", width: 1 } })];
    });
    const layout = baseLayout("Drive shaft speeds (dashed: the ramped speed reference)", {
      height: 380, xaxis: axis("time (s)"), yaxis: axis("motor speed (rad/s)"),
    });
    return { data, layout };
  }

  function wind(series, t, meanMps) {
    if (!(meanMps > 0)) return null;
    const pct = channel(series, "wind_speed_mps").map((v) => (100 * v) / meanMps);
    const meanKn = meanMps / KN;
    const data = [
      line(t, pct, "wind speed", COLORS[0]),
      line([t[0], t[t.length - 1]], [100, 100], `mean, ${+meanKn.toFixed(2)} kn`, "#777", { line: { color: "#777", dash: "dash", width: 1.5 } }),
    ];
    const layout = baseLayout("Wind speed (gusts) in % of the mean", {
      height: 360, xaxis: axis("time (s)"), yaxis: axis("wind speed (% of mean)"),
    });
    return { data, layout };
  }

  // The waterline: a pointed bow, as the CLI's path figure draws it. Returns east and north, m.
  function hullOutline(loa, beam, x, y, psiDeg) {
    const [h, b] = [loa / 2, beam / 2];
    const shape = [[-h, -b * 0.85], [0.15 * loa, -b], [0.38 * loa, -b * 0.6], [h, 0], [0.38 * loa, b * 0.6],
      [0.15 * loa, b], [-h, b * 0.85], [-h, -b * 0.85]];
    const [s, c] = [Math.sin((psiDeg * Math.PI) / 180), Math.cos((psiDeg * Math.PI) / 180)];
    const east = [], north = [];
    for (const [bx, by] of shape) {
      north.push(x + c * bx - s * by);
      east.push(y + s * bx + c * by);
    }
    return { east, north };
  }

  // x north, y east (earth frame, m): drawn with east to the right and north up, equal scales.
  // circle: {x, y, r} (m) around the setpoint, or null.
  function pathFigure(series, vessel, circle) {
    const [x, y, psi] = ["x_m", "y_m", "psi_deg"].map((c) => channel(series, c));
    const { loa, beam } = vessel.hull;
    const n = x.length - 1;
    const start = hullOutline(loa, beam, x[0], y[0], psi[0]);
    const end = hullOutline(loa, beam, x[n], y[n], psi[n]);
    const data = [];
    if (circle) {
      const a = Array.from({ length: 121 }, (_, i) => (i * 2 * Math.PI) / 120);
      data.push(line(a.map((v) => circle.y + circle.r * Math.sin(v)), a.map((v) => circle.x + circle.r * Math.cos(v)),
        `allowed position error (${circle.label})`, "#777", { line: { color: "#777", dash: "dash", width: 1.5 } }));
      data.push({ type: "scatter", mode: "markers", x: [circle.y], y: [circle.x], name: "setpoint",
        marker: { symbol: "cross", size: 10, color: "#333" } });
    }
    data.push(line(y, x, "midship path", "#17becf"));
    data.push(line(start.east, start.north, "waterline at start", "#2ca02c"));
    data.push(line(end.east, end.north, "waterline at end", "#d62728"));
    const layout = baseLayout("Path of midship, with the hull at the start and the end", {
      height: 640,
      hovermode: "closest",
      xaxis: axis("y, east (m)"),
      yaxis: axis("x, north (m)", { scaleanchor: "x", scaleratio: 1 }),
    });
    return { data, layout };
  }

  function displacements(series, t) {
    return stacked("Displacements x/L and y/L (L = Loa) and heading ψ", [
      { title: "x / L (-)", traces: [line(t, channel(series, "x_over_l"), "x / L", COLORS[0])] },
      { title: "y / L (-)", traces: [line(t, channel(series, "y_over_l"), "y / L", COLORS[1])] },
      { title: "heading ψ (deg)", traces: [line(t, channel(series, "psi_deg"), "ψ", COLORS[2])] },
    ]);
  }

  // Every figure of a run, in the paper's order: [{id, figure}] (figures a run lacks are left out).
  // ctx: {vessel, windMeanMps, circle}
  function runFigures(series, ctx) {
    const t = channel(series, "t_s");
    const all = [
      ["plot-forces", forces(series, t)],
      ["plot-azimuth", azimuths(series, t, ctx.vessel)],
      ["plot-thrust", thrusts(series, t, ctx.vessel)],
      ["plot-voltage", voltages(series, t, ctx.vessel)],
      ["plot-wind", wind(series, t, ctx.windMeanMps)],
      ["plot-path", pathFigure(series, ctx.vessel, ctx.circle)],
      ["plot-displacements", displacements(series, t)],
    ];
    return all.filter(([, f]) => f).map(([id, figure]) => ({ id, figure }));
  }

  return { KN, COLORS, isSymmetric, coversHalf, polarPoints, polarFigure, level1Cases, level1Figures, level3Figures,
    operabilityFigures, studyFigures, variantCapability, variantShares, utilisationFigure, siteLimitsFigure, windowCurveFigure, footprintFigures, runFigures, hullOutline };
})();
