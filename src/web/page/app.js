// manifold operator view: draws the views the station streams over /ws and sends the
// operator's actions back (the messages are described in src/web/view_json.h and action.h).
// Plain browser JavaScript, no libraries. window.manifold exposes the page's own state and
// error log, for the operator's console and the browser test.
'use strict';

(function () {
  const $ = (id) => document.getElementById(id);
  const canvas = $('map');
  const ctx = canvas.getContext('2d');
  const ROBOT_COLOURS = ['#1f77b4', '#e4572e', '#2ca02c', '#9467bd', '#ff9f1c', '#17becf',
    '#8c564b', '#e377c2', '#4e79a7', '#bcbd22', '#59a14f', '#7f7f7f'];

  const state = {
    view: null,          // latest view message
    map: null,           // {header, bitmap}
    scan: null,          // latest scan message of the selected robot
    selected: new URLSearchParams(location.search).get('select') || '',  // robot name
    token: new URLSearchParams(location.search).get('token') || '',
    authorized: false,
    socket: null,
    connected: false,
    retryMs: 500,
    nextId: 1,
    pending: new Map(),  // action id -> description
    // World point at the canvas centre, pixels per metre; `auto` until the operator pans or
    // zooms: the camera then keeps fitting the map as it grows and the window changes.
    camera: { x: 0, y: 0, scale: 20, auto: true },
    errors: [],          // the page's own error log
    framesDrawn: 0,
    robotsDrawn: 0,
    mapDrawn: false,
    scanDrawn: false,
    viewsReceived: 0,
    lastViewAt: 0,       // performance.now() of the latest view
  };
  window.manifold = state;

  // ---- error log: kept here, shown in the log, reported to the server ----
  const unsentErrors = [];
  function pageError(message) {
    const text = String(message).slice(0, 480);
    state.errors.push(text);
    log(text, true);
    unsentErrors.push(text);
    flushErrors();
  }
  function flushErrors() {
    while (unsentErrors.length && state.connected) {
      send({ type: 'page_error', message: unsentErrors.shift() });
    }
  }
  window.addEventListener('error', (e) => pageError('error: ' + e.message + ' at ' +
    (e.filename || '?') + ':' + (e.lineno || 0)));
  window.addEventListener('unhandledrejection', (e) => pageError('unhandled rejection: ' +
    (e.reason && e.reason.message ? e.reason.message : e.reason)));

  // Adds a line to the log (newest first) and returns it, so a request's line can later say
  // how it ended.
  function log(text, isError) {
    const li = document.createElement('li');
    setLine(li, text, isError);
    const list = $('log');
    list.insertBefore(li, list.firstChild);
    while (list.children.length > 60) list.removeChild(list.lastChild);
    return li;
  }
  function setLine(li, text, isError) {
    li.textContent = new Date().toLocaleTimeString() + '  ' + text;
    li.className = isError ? 'err' : '';
  }

  // ---- socket ----
  function connect() {
    const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws' +
      (state.token ? '?token=' + encodeURIComponent(state.token) : '');
    const socket = new WebSocket(url);
    socket.binaryType = 'arraybuffer';
    state.socket = socket;
    socket.onopen = () => {
      state.connected = true;
      state.retryMs = 500;
      setLink(true, 'live');
      if (state.selected) send({ type: 'select', robot: state.selected });
      flushErrors();
    };
    socket.onmessage = (e) => {
      if (typeof e.data === 'string') onText(e.data);
      else onMap(e.data);
    };
    socket.onclose = () => {
      state.connected = false;
      state.socket = null;
      const wait = state.retryMs;
      state.retryMs = Math.min(5000, state.retryMs * 2);
      setLink(false, 'reconnecting in ' + (wait / 1000).toFixed(1) + ' s');
      setTimeout(connect, wait);
      updateButtons();
    };
  }

  function send(message) {
    if (!state.socket || !state.connected) return false;
    state.socket.send(JSON.stringify(message));
    return true;
  }

  function setLink(ok, text) {
    const link = $('link');
    link.textContent = text;
    link.className = ok ? 'badge' : 'badge off';
  }

  function onText(text) {
    const m = JSON.parse(text);
    if (m.type === 'hello') {
      state.authorized = m.authorized;
      const role = $('role');
      role.textContent = m.authorized ? 'operator' : (state.token ? 'token refused' : 'view only');
      role.className = m.authorized ? 'badge' : 'badge view';
      $('token-row').style.display = m.authorized ? 'none' : 'flex';
      updateButtons();
    } else if (m.type === 'view') {
      state.view = m;
      state.viewsReceived++;
      state.lastViewAt = performance.now();
      if (state.connected) setLink(true, 'live');
      if (!state.view.robots.some((r) => r.name === state.selected)) state.scan = null;
      updatePanels();
      requestDraw();
    } else if (m.type === 'scan') {
      if (m.robot === state.selected) state.scan = m;
      requestDraw();
    } else if (m.type === 'reply') {
      const request = state.pending.get(m.id);
      state.pending.delete(m.id);
      const text = (request ? request.what : 'request') +
        (m.ok ? ': done' : ': refused — ' + m.error);
      if (request) setLine(request.line, text, !m.ok); else log(text, !m.ok);
    }
  }

  function onMap(buffer) {
    const length = new DataView(buffer).getUint32(0, true);
    const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, length)));
    const blob = new Blob([new Uint8Array(buffer, 4 + length)], { type: 'image/png' });
    createImageBitmap(blob).then((bitmap) => {
      if (state.map && state.map.header.revision > header.revision) return;  // late
      if (state.map) state.map.bitmap.close();
      state.map = { header, bitmap };
      requestDraw();
    }).catch((err) => pageError('map image: ' + err));
  }

  // ---- actions ----
  function act(action, extra) {
    if (!state.token) {
      log('actions need the operator token', true);
      return;
    }
    const id = state.nextId++;
    const message = Object.assign({ type: 'action', id, token: state.token, action }, extra || {});
    const what = action.replace('_', ' ') + (message.robot ? ' ' + message.robot : '') +
      (action === 'goto' ? ' (' + message.x.toFixed(2) + ', ' + message.y.toFixed(2) + ')' : '');
    if (send(message)) {
      state.pending.set(id, { what, line: log(what + ': sent') });
    } else {
      log(what + ': not connected', true);
    }
  }
  $('pause').onclick = () => act('pause', { robot: state.selected });
  $('resume').onclick = () => act('resume', { robot: state.selected });
  $('drop-tag').onclick = () => act('drop_tag', { robot: state.selected });
  $('export').onclick = () => act('export');
  $('end').onclick = () => {
    if (confirm('End the mission now? The robots stop and the outputs are written.')) {
      act('end_mission');
    }
  };
  $('token-row').onsubmit = (e) => {
    e.preventDefault();
    state.token = $('token').value.trim();
    if (state.socket) state.socket.close();  // reconnects with the token
  };

  function updateButtons() {
    const canAct = state.connected && !!state.token && !(state.view && state.view.ended);
    const robot = canAct && !!robotByName(state.selected);
    for (const id of ['pause', 'resume', 'drop-tag']) $(id).disabled = !robot;
    $('export').disabled = !canAct;
    $('end').disabled = !canAct;
  }

  function robotByName(name) {
    if (!state.view || !name) return null;
    return state.view.robots.find((r) => r.name === name) || null;
  }

  function select(name) {
    state.selected = state.selected === name ? '' : name;
    state.scan = null;
    send({ type: 'select', robot: state.selected });
    updatePanels();
    requestDraw();
  }

  // ---- side panels ----
  function fmtTime(s) {
    if (s < 0) return '∞';
    const m = Math.floor(s / 60);
    return m + ':' + String(Math.floor(s % 60)).padStart(2, '0');
  }

  function colourOf(index) { return ROBOT_COLOURS[index % ROBOT_COLOURS.length]; }

  function updatePanels() {
    const v = state.view;
    if (!v) return;
    $('title').textContent = v.title || 'manifold';
    $('clock').textContent = fmtTime(v.clock_s);
    $('time-left').textContent = v.ended ? 'ended' : fmtTime(v.time_left_s);
    $('mode').textContent = v.mode === 'replay' ?
      'replay' + (v.speed > 0 ? ' ×' + v.speed : '') : 'live mission';
    const body = $('robots').tBodies[0];
    body.textContent = '';
    v.robots.forEach((r, i) => {
      const tr = document.createElement('tr');
      if (r.name === state.selected) tr.className = 'sel';
      const lagWarn = r.lag_s > 1 ? ' warn' : '';
      const ageWarn = r.scan_age_s > 2 ? ' warn' : '';
      tr.innerHTML = '<td><span class="dot"></span></td><td></td><td><span class="state"></span></td>' +
        '<td class="num' + lagWarn + '"></td><td class="num"></td><td class="num' + ageWarn + '"></td>';
      tr.cells[0].firstChild.style.background = colourOf(i);
      tr.cells[1].textContent = r.name;
      const badge = tr.cells[2].firstChild;
      badge.textContent = r.state;
      badge.className = 'state st-' + r.state.replace(/ /g, '-');
      badge.title = r.detail;
      tr.cells[3].textContent = r.lag_s.toFixed(2) + ' s';
      tr.cells[4].textContent = r.queue;
      tr.cells[5].textContent = r.scan_age_s < 0 ? 'never' : r.scan_age_s.toFixed(1) + ' s';
      tr.onclick = () => select(r.name);
      body.appendChild(tr);
    });
    const r = robotByName(state.selected);
    $('selected-name').textContent = r ? r.name + ' — ' + r.state + (r.detail ? ' (' + r.detail + ')' : '') :
      'no robot selected — click one';
    $('selected-details').textContent = r ? [
      r.pose ? 'at (' + r.pose[0].toFixed(2) + ', ' + r.pose[1].toFixed(2) + ') m, ' +
        (r.pose[2] * 180 / Math.PI).toFixed(0) + '°' : 'no pose yet',
      r.nodes + ' nodes', r.distance_m.toFixed(1) + ' m driven',
      r.dropped ? r.dropped + ' scans dropped' : '',
      r.component >= 0 ? 'component ' + (r.component + 1) : ''].filter(Boolean).join(' · ') : '';
    const victims = v.landmarks.filter((l) => l.type === 'victim').length;
    $('summary').textContent = v.components.length + ' map component' +
      (v.components.length === 1 ? '' : 's') + ' · ' + v.closures_total + ' loop closure' +
      (v.closures_total === 1 ? '' : 's') + ' · ' + v.frontiers.length + ' frontiers · ' +
      victims + ' victim' + (victims === 1 ? '' : 's') + ' · ' + (v.landmarks.length - victims) +
      ' tag' + (v.landmarks.length - victims === 1 ? '' : 's');
    const list = $('landmarks');
    list.textContent = '';
    for (const l of v.landmarks) {
      const li = document.createElement('li');
      const mark = document.createElement('i');
      mark.className = 'sym ' + (l.type === 'victim' ? 'victim' : 'tag');
      li.appendChild(mark);
      li.append((l.type === 'victim' ? ' victim ' : ' tag ') + l.id +
        (l.label && l.label !== String(l.id) ? ' “' + l.label + '”' : '') +
        ' at (' + l.p[0].toFixed(2) + ', ' + l.p[1].toFixed(2) + ')');
      li.onclick = () => {
        state.camera.auto = false;
        state.camera.x = l.p[0];
        state.camera.y = l.p[1];
        requestDraw();
      };
      list.appendChild(li);
    }
    updateButtons();
  }

  // ---- camera: world (x right, y up) <-> canvas pixels ----
  const toScreen = (x, y) => [canvas.width / 2 + (x - state.camera.x) * state.camera.scale,
    canvas.height / 2 - (y - state.camera.y) * state.camera.scale];
  const toWorld = (px, py) => [state.camera.x + (px - canvas.width / 2) / state.camera.scale,
    state.camera.y - (py - canvas.height / 2) / state.camera.scale];

  function bounds() {
    if (state.map) {
      const h = state.map.header;
      return [h.origin[0], h.origin[1], h.origin[0] + h.width * h.resolution_m,
        h.origin[1] + h.height * h.resolution_m];
    }
    const poses = state.view ? state.view.robots.filter((r) => r.pose).map((r) => r.pose) : [];
    if (!poses.length) return null;
    const xs = poses.map((p) => p[0]), ys = poses.map((p) => p[1]);
    return [Math.min(...xs) - 5, Math.min(...ys) - 5, Math.max(...xs) + 5, Math.max(...ys) + 5];
  }

  // Fits the map into the canvas, clear of the zoom buttons (left) and the legend (right).
  function fit() {
    const b = bounds();
    if (!b || !canvas.width) return;
    const dpr = devicePixelRatio;
    const left = 56 * dpr;
    const right = canvas.width - ($('legend').offsetWidth + 20) * dpr;
    const top = 10 * dpr, bottom = canvas.height - 10 * dpr;
    if (right - left < 100 || bottom - top < 100) return;
    state.camera.scale = Math.min((right - left) / Math.max(1, b[2] - b[0]),
      (bottom - top) / Math.max(1, b[3] - b[1]));
    // The world centre of the box, placed at the box's centre.
    const cx = (b[0] + b[2]) / 2, cy = (b[1] + b[3]) / 2;
    state.camera.x = cx - ((left + right) / 2 - canvas.width / 2) / state.camera.scale;
    state.camera.y = cy + ((top + bottom) / 2 - canvas.height / 2) / state.camera.scale;
  }

  function zoom(factor, px, py) {
    state.camera.auto = false;
    const [wx, wy] = toWorld(px, py);
    state.camera.scale = Math.min(400, Math.max(0.5, state.camera.scale * factor));
    const [nx, ny] = toWorld(px, py);
    state.camera.x += wx - nx;
    state.camera.y += wy - ny;
    requestDraw();
  }

  $('zoom-in').onclick = () => zoom(1.4, canvas.width / 2, canvas.height / 2);
  $('zoom-out').onclick = () => zoom(1 / 1.4, canvas.width / 2, canvas.height / 2);
  $('zoom-fit').onclick = () => { state.camera.auto = true; requestDraw(); };
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    zoom(Math.exp(-e.deltaY * 0.0015), (e.clientX - r.left) * devicePixelRatio,
      (e.clientY - r.top) * devicePixelRatio);
  }, { passive: false });

  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, cx: state.camera.x, cy: state.camera.y, moved: false };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 4) drag.moved = true;
    if (!drag.moved) return;
    state.camera.auto = false;
    state.camera.x = drag.cx - dx * devicePixelRatio / state.camera.scale;
    state.camera.y = drag.cy + dy * devicePixelRatio / state.camera.scale;
    requestDraw();
  });
  canvas.addEventListener('pointerup', (e) => {
    const click = drag && !drag.moved;
    drag = null;
    if (!click) return;
    const r = canvas.getBoundingClientRect();
    onMapClick((e.clientX - r.left) * devicePixelRatio, (e.clientY - r.top) * devicePixelRatio);
  });

  // A click on a robot selects it; elsewhere it sends the selected robot there.
  function onMapClick(px, py) {
    if (!state.view) return;
    let best = null, bestD = 14 * devicePixelRatio;
    for (const r of state.view.robots) {
      if (!r.pose) continue;
      const [sx, sy] = toScreen(r.pose[0], r.pose[1]);
      const d = Math.hypot(sx - px, sy - py);
      if (d < bestD) { best = r; bestD = d; }
    }
    if (best) return select(best.name);
    if (!robotByName(state.selected)) {
      showHint('select a robot first, then click where it should go');
      return;
    }
    const [x, y] = toWorld(px, py);
    act('goto', { robot: state.selected, x, y });
  }

  let hintTimer = 0;
  function showHint(text) {
    const hint = $('hint');
    hint.textContent = text;
    hint.style.display = 'block';
    clearTimeout(hintTimer);
    hintTimer = setTimeout(() => { hint.style.display = 'none'; }, 2500);
  }

  // ---- drawing ----
  let drawPending = false;
  function requestDraw() {
    if (drawPending) return;
    drawPending = true;
    requestAnimationFrame(() => { drawPending = false; draw(); });
  }

  function resize() {
    const r = canvas.getBoundingClientRect();
    const w = Math.max(1, Math.round(r.width * devicePixelRatio));
    const h = Math.max(1, Math.round(r.height * devicePixelRatio));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
  }
  window.addEventListener('resize', () => { resize(); requestDraw(); });

  function draw() {
    resize();
    if (state.camera.auto) fit();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#c8ccd2';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    drawMap();
    const v = state.view;
    let robots = 0;
    if (v) {
      drawClosures(v.closures);
      drawFrontiers(v.frontiers);
      v.robots.forEach((r, i) => drawTrail(r, colourOf(i)));
      drawScan();
      v.robots.forEach((r, i) => drawGoal(r, colourOf(i)));
      drawLandmarks(v.landmarks);
      v.robots.forEach((r, i) => { if (drawRobot(r, colourOf(i))) robots++; });
    }
    drawScaleBar();
    state.robotsDrawn = robots;
    state.framesDrawn++;
    // The page's own account of itself, readable from the DOM (e.g. chromium --dump-dom).
    const data = document.documentElement.dataset;
    data.frames = state.framesDrawn;
    data.robotsDrawn = robots;
    data.mapDrawn = state.mapDrawn ? 1 : 0;
    data.errors = state.errors.length;
  }

  function drawMap() {
    if (!state.map) return;
    const h = state.map.header;
    const [x0, y0] = toScreen(h.origin[0], h.origin[1] + h.height * h.resolution_m);
    const size = h.resolution_m * state.camera.scale;
    ctx.imageSmoothingEnabled = size < 2;
    ctx.drawImage(state.map.bitmap, x0, y0, h.width * size, h.height * size);
    state.mapDrawn = true;
  }

  function polyline(flat) {
    ctx.beginPath();
    for (let k = 0; k + 1 < flat.length; k += 2) {
      const [sx, sy] = toScreen(flat[k], flat[k + 1]);
      if (k === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
    }
    ctx.stroke();
  }

  function drawTrail(r, colour) {
    if (r.trail.length < 4) return;
    ctx.strokeStyle = colour;
    ctx.globalAlpha = 0.8;
    ctx.lineWidth = 2 * devicePixelRatio;
    ctx.lineJoin = 'round';
    polyline(r.trail);
    ctx.globalAlpha = 1;
  }

  function drawClosures(closures) {
    ctx.strokeStyle = '#c026d3';
    ctx.lineWidth = 1.5 * devicePixelRatio;
    ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
    for (const c of closures) polyline([c.a[0], c.a[1], c.b[0], c.b[1]]);
    ctx.setLineDash([]);
  }

  function drawFrontiers(frontiers) {
    ctx.fillStyle = '#22a884';
    const s = 4 * devicePixelRatio;
    for (const f of frontiers) {
      const [x, y] = toScreen(f.p[0], f.p[1]);
      ctx.beginPath();
      ctx.moveTo(x, y - s); ctx.lineTo(x + s, y); ctx.lineTo(x, y + s); ctx.lineTo(x - s, y);
      ctx.closePath();
      ctx.fill();
    }
  }

  function drawScan() {
    const s = state.scan;
    if (!s || !robotByName(s.robot)) return;
    ctx.fillStyle = '#ff3b1f';
    const d = Math.max(1.5, 2 * devicePixelRatio);
    for (let k = 0; k + 1 < s.points.length; k += 2) {
      const [x, y] = toScreen(s.points[k], s.points[k + 1]);
      ctx.fillRect(x - d / 2, y - d / 2, d, d);
    }
    state.scanDrawn = s.points.length > 0;
  }

  function drawGoal(r, colour) {
    if (!r.goal) return;
    const [gx, gy] = toScreen(r.goal[0], r.goal[1]);
    if (r.pose) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1 * devicePixelRatio;
      ctx.setLineDash([2 * devicePixelRatio, 4 * devicePixelRatio]);
      polyline([r.pose[0], r.pose[1], r.goal[0], r.goal[1]]);
      ctx.setLineDash([]);
    }
    const s = 6 * devicePixelRatio;
    ctx.strokeStyle = colour;
    ctx.lineWidth = 3 * devicePixelRatio;
    ctx.beginPath();
    ctx.moveTo(gx - s, gy - s); ctx.lineTo(gx + s, gy + s);
    ctx.moveTo(gx + s, gy - s); ctx.lineTo(gx - s, gy + s);
    ctx.stroke();
  }

  function drawLandmarks(landmarks) {
    const s = 5 * devicePixelRatio;
    ctx.font = (11 * devicePixelRatio) + 'px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    for (const l of landmarks) {
      const [x, y] = toScreen(l.p[0], l.p[1]);
      if (l.type === 'victim') {
        ctx.fillStyle = '#d62728';
        ctx.beginPath();
        ctx.arc(x, y, s * 1.2, 0, 2 * Math.PI);
        ctx.fill();
        ctx.fillStyle = '#fff';
        ctx.fillRect(x - s * 0.25, y - s * 0.8, s * 0.5, s * 1.6);
        ctx.fillRect(x - s * 0.8, y - s * 0.25, s * 1.6, s * 0.5);
      } else {
        ctx.fillStyle = '#f2b705';
        ctx.strokeStyle = '#7a5c00';
        ctx.lineWidth = 1;
        ctx.fillRect(x - s * 0.8, y - s * 0.8, s * 1.6, s * 1.6);
        ctx.strokeRect(x - s * 0.8, y - s * 0.8, s * 1.6, s * 1.6);
      }
      const label = l.type === 'victim' ? (l.label || 'victim ' + l.id) : 'tag ' + l.id;
      ctx.fillStyle = '#1c2330';
      ctx.fillText(label, x + s * 1.6, y);
    }
  }

  // A robot: an arrow along its heading in its colour, ringed by its state.
  function drawRobot(r, colour) {
    if (!r.pose) return false;
    const [x, y] = toScreen(r.pose[0], r.pose[1]);
    const s = Math.max(8 * devicePixelRatio, 0.35 * state.camera.scale);
    const dim = r.state === 'disconnected' || r.state === 'lost';
    ctx.save();
    ctx.translate(x, y);
    if (r.name === state.selected) {
      ctx.strokeStyle = '#111';
      ctx.lineWidth = 2 * devicePixelRatio;
      ctx.beginPath();
      ctx.arc(0, 0, s * 1.6, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.rotate(-r.pose[2]);
    ctx.globalAlpha = dim ? 0.45 : 1;
    ctx.fillStyle = colour;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 1.5 * devicePixelRatio;
    ctx.beginPath();
    ctx.moveTo(s * 1.2, 0);
    ctx.lineTo(-s * 0.8, s * 0.75);
    ctx.lineTo(-s * 0.4, 0);
    ctx.lineTo(-s * 0.8, -s * 0.75);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    ctx.restore();
    ctx.globalAlpha = 1;
    if (r.state === 'paused' || dim) {
      ctx.strokeStyle = r.state === 'paused' ? '#6b7280' : '#b2452f';
      ctx.lineWidth = 2 * devicePixelRatio;
      ctx.setLineDash(r.state === 'paused' ? [] : [3 * devicePixelRatio, 3 * devicePixelRatio]);
      ctx.beginPath();
      ctx.arc(x, y, s * 1.3, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.font = '600 ' + (12 * devicePixelRatio) + 'px system-ui, sans-serif';
    ctx.textBaseline = 'bottom';
    ctx.lineWidth = 3 * devicePixelRatio;
    ctx.strokeStyle = 'rgba(255,255,255,0.85)';
    const label = r.name + (r.state === 'paused' ? ' (paused)' : dim ? ' (' + r.state + ')' : '');
    ctx.strokeText(label, x + s, y - s);
    ctx.fillStyle = '#1c2330';
    ctx.fillText(label, x + s, y - s);
    return true;
  }

  // A bar of 1, 2 or 5 x 10^k metres, about 120 px long, bottom left.
  function drawScaleBar() {
    const target = 120 * devicePixelRatio / state.camera.scale;
    const p = Math.pow(10, Math.floor(Math.log10(target)));
    const metres = [5, 2, 1].map((m) => m * p).find((m) => m <= target) || p;
    const len = metres * state.camera.scale;
    const x = 14 * devicePixelRatio, y = canvas.height - 18 * devicePixelRatio;
    ctx.fillStyle = 'rgba(255,255,255,0.9)';
    ctx.fillRect(x - 6, y - 22 * devicePixelRatio, len + 12, 30 * devicePixelRatio);
    ctx.fillStyle = '#1c2330';
    ctx.fillRect(x, y, len, 4 * devicePixelRatio);
    ctx.fillRect(x, y - 5 * devicePixelRatio, 2 * devicePixelRatio, 9 * devicePixelRatio);
    ctx.fillRect(x + len - 2 * devicePixelRatio, y - 5 * devicePixelRatio, 2 * devicePixelRatio,
      9 * devicePixelRatio);
    ctx.font = (12 * devicePixelRatio) + 'px system-ui, sans-serif';
    ctx.textBaseline = 'bottom';
    ctx.fillText(String(Number(metres.toPrecision(2))) + ' m', x, y - 6 * devicePixelRatio);
  }

  // A live socket without views for a while: the station is busy or stuck; say so.
  setInterval(() => {
    if (!state.connected || !state.lastViewAt || (state.view && state.view.ended)) return;
    const age = (performance.now() - state.lastViewAt) / 1000;
    if (age > 3) setLink(false, 'no view for ' + age.toFixed(0) + ' s');
  }, 1000);

  resize();
  connect();
  requestDraw();
})();
