// The report's animation of the pier(s): reads the JSON in #anim-data, draws every pier
// side by side on one clock into #anim-canvas and the deck accelerations with a cursor
// into #anim-plot. Controls: #anim-play, #anim-scrub, #anim-speed; #anim-time shows the
// animation's time in seconds. No network, no libraries.
(function () {
  "use strict";
  var el = function (id) { return document.getElementById(id); };
  var D = JSON.parse(el("anim-data").textContent);
  var canvas = el("anim-canvas"), ctx = canvas.getContext("2d");
  var plot = el("anim-plot"), pctx = plot.getContext("2d");
  var play = el("anim-play"), scrub = el("anim-scrub"), speed = el("anim-speed"), timeText = el("anim-time");
  var COLORS = ["#1f77b4", "#e66101", "#2ca02c", "#9467bd"];
  var state = { t: 0, playing: false, last: null };

  function frameAt(t) {
    var k = Math.round(t * D.rate);
    return Math.max(0, Math.min(D.frames - 1, k));
  }

  // Rotates p about c clockwise by phi (y up).
  function rot(p, c, phi) {
    var dx = p[0] - c[0], dy = p[1] - c[1], cs = Math.cos(phi), sn = Math.sin(phi);
    return [c[0] + dx * cs + dy * sn, c[1] - dx * sn + dy * cs];
  }

  // The drawn geometry of pier P at frame k, in metres (y up, base centre at the origin).
  function shape(P, k) {
    var b = P.b, h = P.h, ph = P.phase[k], theta = P.theta[k];
    var phi = theta * D.rotation;
    var rocking = ph === 1 || ph === 2 || ph === 3 || (P.kind === "rigid" && theta !== 0);
    var left = [-b, 0], right = [b, 0];
    if (P.type === "block") {
      var corners = [[-b, 0], [b, 0], [b, h], [-b, h]];
      if (rocking) {
        var c = theta >= 0 ? right : left;
        corners = corners.map(function (p) { return rot(p, c, phi); });
      }
      return { block: corners, apex: [0, h], feet: [corners[0], corners[1]], phi: rocking ? phi : 0 };
    }
    if (!rocking) {
      var u1 = P.kind === "rigid" ? 0 : P.u1[k] * D.deformation;
      var u2 = P.kind === "rigid" ? 0 : P.u2[k] * D.deformation;
      return { apex: [u1, h + u2], feet: [left, right], phi: 0 };
    }
    var pivot = theta >= 0 ? right : left;
    var apex = rot([0, h], pivot, phi);
    var R = Math.hypot(apex[0] - pivot[0], apex[1] - pivot[1]);
    var e = P.v[k] * D.deformation / R;
    apex = [apex[0] + (apex[0] - pivot[0]) * e, apex[1] + (apex[1] - pivot[1]) * e];
    var other = rot(theta >= 0 ? left : right, pivot, phi);
    return { apex: apex, feet: theta >= 0 ? [other, right] : [left, other], phi: phi };
  }

  function drawPier(P, i, k, t, x0, w, hpx) {
    var ground = hpx - 46;
    var span = Math.max(P.h * 1.3, P.b * 6);
    var s = (hpx - 80) / span;
    var xg = P.xg[k] * D.ground;
    var X = function (p) { return x0 + w / 2 + (p[0] + xg) * s; };
    var Y = function (p) { return ground - p[1] * s; };
    // The ground, moving with xg.
    ctx.fillStyle = "#d9cbb0";
    ctx.fillRect(x0 + 4, ground, w - 8, 14);
    ctx.strokeStyle = "#8a7a5a";
    ctx.lineWidth = 1;
    var off = ((xg * s) % 16 + 16) % 16;
    for (var gx = x0 + 4 + off; gx < x0 + w - 12; gx += 16) {
      ctx.beginPath(); ctx.moveTo(gx, ground + 14); ctx.lineTo(gx + 10, ground); ctx.stroke();
    }
    var g = shape(P, k);
    var over = P.phase[k] === 3;
    ctx.strokeStyle = over ? "#d62728" : COLORS[i % 4];
    ctx.fillStyle = ctx.strokeStyle;
    ctx.lineWidth = 4;
    if (g.block) {
      ctx.beginPath();
      g.block.forEach(function (p, j) { if (j) ctx.lineTo(X(p), Y(p)); else ctx.moveTo(X(p), Y(p)); });
      ctx.closePath(); ctx.globalAlpha = 0.3; ctx.fill(); ctx.globalAlpha = 1; ctx.stroke();
    } else {
      g.feet.forEach(function (f) {
        ctx.beginPath(); ctx.moveTo(X(f), Y(f)); ctx.lineTo(X(g.apex), Y(g.apex)); ctx.stroke();
      });
      // The deck: a slab on the apex, turning with the frame.
      var dw = Math.max(2.4 * P.b, 0.25 * P.h), dh = 0.05 * P.h;
      var c = g.apex, cs = Math.cos(g.phi), sn = Math.sin(g.phi);
      var pts = [[-dw / 2, 0], [dw / 2, 0], [dw / 2, dh], [-dw / 2, dh]].map(function (p) {
        return [c[0] + p[0] * cs + p[1] * sn, c[1] - p[0] * sn + p[1] * cs];
      });
      ctx.beginPath();
      pts.forEach(function (p, j) { if (j) ctx.lineTo(X(p), Y(p)); else ctx.moveTo(X(p), Y(p)); });
      ctx.closePath(); ctx.fill();
    }
    // The feet; a lifted one is hollow.
    g.feet.forEach(function (f) {
      ctx.beginPath(); ctx.arc(X(f), Y(f), 5, 0, 2 * Math.PI);
      ctx.lineWidth = 2;
      if (f[1] > 1e-9) { ctx.fillStyle = "#fff"; ctx.fill(); ctx.stroke(); } else { ctx.fillStyle = "#333"; ctx.fill(); }
    });
    // A flash at each impact, on the landing foot.
    var win = Math.max(0.04, 0.12 * parseFloat(speed.value));
    P.impacts.forEach(function (im) {
      var dt = t - im[0];
      if (dt >= 0 && dt < win) {
        var foot = im[1] < 0 ? [-P.b, 0] : [P.b, 0];
        ctx.beginPath(); ctx.arc(X(foot), Y(foot), 16 * (1 - dt / win) + 6, 0, 2 * Math.PI);
        ctx.fillStyle = "rgba(255, 200, 0, 0.75)"; ctx.fill();
      }
    });
    ctx.fillStyle = "#222";
    ctx.font = "14px sans-serif";
    ctx.textAlign = "center";
    var label = P.label + (over ? " (overturned)" : "");
    ctx.fillText(label, x0 + w / 2, 20);
    ctx.font = "12px sans-serif";
    ctx.fillText("θ/θcr = " + (P.theta[k] / P.theta_cr).toFixed(3) + ", deck " + P.accel[k].toFixed(3) + " g", x0 + w / 2, 38);
  }

  var plotBase = null;
  function drawPlotBase() {
    var W = plot.width, H = plot.height, L = 56, B = 24;
    pctx.fillStyle = "#fff"; pctx.fillRect(0, 0, W, H);
    var amax = 0;
    D.piers.forEach(function (P) { P.accel.forEach(function (a) { amax = Math.max(amax, Math.abs(a)); }); });
    amax = amax > 0 ? amax * 1.1 : 1;
    var X = function (t) { return L + (W - L - 10) * t / Math.max(D.t_end, 1e-9); };
    var Y = function (a) { return (H - B) / 2 - a / amax * ((H - B) / 2 - 6); };
    pctx.strokeStyle = "#bbb"; pctx.lineWidth = 1;
    pctx.beginPath(); pctx.moveTo(L, Y(0)); pctx.lineTo(W - 10, Y(0)); pctx.stroke();
    pctx.fillStyle = "#333"; pctx.font = "12px sans-serif"; pctx.textAlign = "right";
    pctx.fillText(amax.toFixed(2), L - 4, Y(amax) + 4);
    pctx.fillText("0", L - 4, Y(0) + 4);
    pctx.fillText((-amax).toFixed(2), L - 4, Y(-amax) + 4);
    pctx.textAlign = "center";
    pctx.fillText("deck acceleration [g] against t [s], 0 to " + D.t_end.toFixed(2) + " s", W / 2, H - 6);
    D.piers.forEach(function (P, i) {
      pctx.strokeStyle = COLORS[i % 4]; pctx.beginPath();
      P.accel.forEach(function (a, k) { var x = X(k / D.rate), y = Y(a); if (k) pctx.lineTo(x, y); else pctx.moveTo(x, y); });
      pctx.stroke();
    });
    plotBase = pctx.getImageData(0, 0, W, H);
    return X;
  }
  var plotX = drawPlotBase();

  function draw() {
    var t = state.t, k = frameAt(t);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    var n = D.piers.length, w = canvas.width / n;
    D.piers.forEach(function (P, i) { drawPier(P, i, k, t, i * w, w, canvas.height); });
    pctx.putImageData(plotBase, 0, 0);
    pctx.strokeStyle = "#d62728"; pctx.lineWidth = 2;
    pctx.beginPath(); pctx.moveTo(plotX(t), 0); pctx.lineTo(plotX(t), plot.height - 24); pctx.stroke();
    timeText.textContent = t.toFixed(3) + " s";
  }

  function tick(now) {
    if (!state.playing) { state.last = null; return; }
    if (state.last !== null) {
      state.t += (now - state.last) / 1000 * parseFloat(speed.value);
    }
    state.last = now;
    if (state.t >= D.t_end) { state.t = D.t_end; setPlaying(false); }
    scrub.value = state.t;
    draw();
    if (state.playing) requestAnimationFrame(tick);
  }

  function setPlaying(p) {
    state.playing = p;
    play.textContent = p ? "Pause" : "Play";
    if (p) {
      if (state.t >= D.t_end) state.t = 0;
      state.last = null;
      requestAnimationFrame(tick);
    }
  }

  play.addEventListener("click", function () { setPlaying(!state.playing); });
  scrub.addEventListener("input", function () { state.t = parseFloat(scrub.value); draw(); });
  scrub.max = D.t_end;
  scrub.step = 1 / D.rate;
  draw();
})();
