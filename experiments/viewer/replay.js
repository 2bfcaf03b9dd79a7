// The trussmorph replay page: decodes the data `trussmorph view` embedded (replay_data.cpp), replays
// the plan or the trace in time, draws it with three.js and offers window.trussmorph for programs.
//   window.trussmorph.seek(120); window.trussmorph.stateAt(120).robots[0].carrying
//   replay.html?selftest&times=0,5.5,10   writes {states: [stateAt(t)...], ...} into <pre id="selftest">
(function () {
  'use strict';

  const marks = { script: performance.now() };  // ms since navigation start, for the self-test
  const pageErrors = [];
  window.addEventListener('error', (e) => pageErrors.push(String(e.message)));

  // ---------------------------------------------------------------- data
  function decode(text, Type) {
    const bin = atob(text);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  }

  const raw = JSON.parse(document.getElementById('trussmorph-data').textContent);
  if (raw.format !== 'trussmorph.replay' || raw.version !== 1) throw new Error('not a trussmorph replay, version 1');
  const xyz = decode(raw.nodes.xyz, Int32Array);
  const ends = decode(raw.bars.ends, Int32Array);
  const nodeCount = raw.nodes.count;
  const barCount = raw.bars.count;
  const plan = raw.plan;
  const sourceCount = plan.sourceBars;
  const targetBars = decode(plan.targetBars, Int32Array);
  const moves = {
    count: plan.moves.count,
    element: decode(plan.moves.element, Int32Array),
    from: decode(plan.moves.from, Int32Array),
    to: decode(plan.moves.to, Int32Array),
    pathStart: decode(plan.moves.pathStart, Int32Array),
    path: decode(plan.moves.path, Int32Array),
  };
  const ACTIONS = raw.actions;
  const A = {};
  ACTIONS.forEach((name, i) => { A[name] = i; });
  const traceMode = raw.trace !== null;
  const rows = traceMode ? {
    count: raw.trace.rows,
    robot: decode(raw.trace.robot, Int32Array),
    action: decode(raw.trace.action, Uint8Array),
    start: decode(raw.trace.start, Float64Array),
    end: decode(raw.trace.end, Float64Array),
    element: decode(raw.trace.element, Int32Array),
    a: decode(raw.trace.a, Int32Array),
    b: decode(raw.trace.b, Int32Array),
  } : null;
  const robotCount = traceMode ? raw.trace.robots : 0;

  const nodeName = (n) => xyz[3 * n] + ',' + xyz[3 * n + 1] + ',' + xyz[3 * n + 2];
  const barName = (l) => nodeName(ends[2 * l]) + '-' + nodeName(ends[2 * l + 1]);
  const barType = (l) => {
    const p = ends[2 * l], q = ends[2 * l + 1];
    let d = 0;
    for (let k = 0; k < 3; ++k) d += (xyz[3 * p + k] - xyz[3 * q + k]) ** 2;
    return d;  // 1 side, 2 diagonal, 3 body
  };
  const barKey = new Map();
  for (let l = 0; l < barCount; ++l) barKey.set(Math.min(ends[2 * l], ends[2 * l + 1]) * nodeCount + Math.max(ends[2 * l], ends[2 * l + 1]), l);
  function barOf(p, q) {
    const lo = Math.min(p, q), hi = Math.max(p, q);
    const l = barKey.get(lo * nodeCount + hi);
    return l === undefined ? -1 : l;
  }
  // The row's bar (its ends a, b), or -1.
  const rowBar = traceMode ? new Int32Array(rows.count) : null;
  if (traceMode) {
    for (let i = 0; i < rows.count; ++i) {
      const a = rows.a[i], b = rows.b[i];
      rowBar[i] = a >= 0 && b >= 0 ? barOf(a, b) : -1;
    }
  }
  const isTarget = new Uint8Array(barCount);
  for (const l of targetBars) isTarget[l] = 1;
  const movesOfElement = new Map();
  for (let m = 0; m < moves.count; ++m) {
    const e = moves.element[m];
    if (!movesOfElement.has(e)) movesOfElement.set(e, []);
    movesOfElement.get(e).push(m);
  }

  // ---------------------------------------------------------------- state
  // A state: which bar locations hold which element, stored counts per node, robots, moves done.
  function freshState() {
    const s = {
      elementAt: new Int32Array(barCount).fill(-1),
      stored: new Int32Array(nodeCount),
      present: 0, storedTotal: 0, movesDone: 0, applied: 0,
      version: 0,  // bumps at every change of the bars or stored elements
      onStructure: new Uint8Array(robotCount),
      node: new Int32Array(robotCount).fill(-1),
      gripOld: new Int32Array(robotCount).fill(-1),
      gripNew: new Int32Array(robotCount).fill(-1),
      carrying: new Int32Array(robotCount).fill(-1),
      active: new Int32Array(robotCount).fill(-1),   // the row under way (begun, not ended), for drawing
      freeBar: new Int32Array(robotCount).fill(-1),  // where the free half rests (drawing only)
      moving: -1,  // plan mode: the move under way
    };
    for (let e = 0; e < sourceCount; ++e) s.elementAt[e] = e;
    s.present = sourceCount;
    return s;
  }
  function copyState(s) {
    const c = Object.assign({}, s);
    for (const k of Object.keys(s)) if (ArrayBuffer.isView(s[k])) c[k] = s[k].slice();
    return c;
  }
  function restore(into, from) {
    for (const k of Object.keys(from)) {
      if (ArrayBuffer.isView(from[k])) into[k].set(from[k]); else into[k] = from[k];
    }
    into.version += 1;
  }

  function take(s, where) {  // an element leaves a location (bar id, or -(node+1))
    if (where >= 0) { s.elementAt[where] = -1; s.present -= 1; } else { s.stored[-where - 1] -= 1; s.storedTotal -= 1; }
    s.version += 1;
  }
  function put(s, where, element) {
    if (where >= 0) { s.elementAt[where] = element; s.present += 1; } else { s.stored[-where - 1] += 1; s.storedTotal += 1; }
    s.version += 1;
  }

  // Trace mode: every row's beginning and end in time order (at one instant: ends of actions that
  // took time, then zero-length rows, then beginnings), as the trace checker replays them.
  const CHECKPOINT = 2048;
  let events = null;  // {time: Float64Array, code: Int32Array} code = row * 4 + phase
  let checkpoints = [];
  let duration = 0;
  let moveEnds = null;  // times at which a move completes (trace: end of attach/store; plan: 1..M)

  function buildEvents() {
    const n = rows.count;
    let count = 0;
    for (let i = 0; i < n; ++i) count += rows.end[i] > rows.start[i] ? 2 : 1;
    const order = new Uint32Array(count);
    const time = new Float64Array(count);
    const code = new Int32Array(count);
    let k = 0;
    for (let i = 0; i < n; ++i) {
      if (rows.end[i] > rows.start[i]) {
        time[k] = rows.start[i]; code[k] = i * 4 + 2; ++k;
        time[k] = rows.end[i]; code[k] = i * 4 + 0; ++k;
      } else {
        time[k] = rows.start[i]; code[k] = i * 4 + 1; ++k;
      }
    }
    for (let i = 0; i < count; ++i) order[i] = i;
    order.sort((x, y) => (time[x] - time[y]) || ((code[x] & 3) - (code[y] & 3)) || (code[x] - code[y]));
    events = { time: new Float64Array(count), code: new Int32Array(count) };
    for (let i = 0; i < count; ++i) { events.time[i] = time[order[i]]; events.code[i] = code[order[i]]; }
    const doneTimes = [];
    for (let i = 0; i < n; ++i) {
      duration = Math.max(duration, rows.end[i]);
      if (rows.action[i] === A.attach || rows.action[i] === A.store) doneTimes.push(rows.end[i]);
    }
    moveEnds = Float64Array.from(doneTimes).sort();
  }

  function beginRow(s, i) {
    const r = rows.robot[i], act = rows.action[i], bar = rowBar[i];
    if (act === A.start) {
      if (bar >= 0) { s.onStructure[r] = 1; s.node[r] = rows.a[i]; s.gripOld[r] = bar; }
    } else if (act === A.grip) {
      if (!s.onStructure[r]) { s.onStructure[r] = 1; s.node[r] = rows.a[i]; }
      if (s.gripOld[r] < 0) s.gripOld[r] = bar; else s.gripNew[r] = bar;
      s.freeBar[r] = -1;
    }
    if (rows.end[i] > rows.start[i]) s.active[r] = i;
  }
  function ungrip(s, r, bar) {
    if (s.gripNew[r] === bar) s.gripNew[r] = -1;
    else if (s.gripOld[r] === bar) { s.gripOld[r] = s.gripNew[r]; s.gripNew[r] = -1; }
  }
  function endRow(s, i) {
    const r = rows.robot[i], act = rows.action[i], bar = rowBar[i];
    if (act === A.release) {
      ungrip(s, r, bar);
      if (s.gripOld[r] < 0) { s.onStructure[r] = 0; s.node[r] = -1; s.freeBar[r] = -1; } else s.freeBar[r] = bar;
    } else if (act === A.translate) {
      s.node[r] = rows.b[i];
      s.freeBar[r] = -1;
    } else if (act === A.detach) {
      take(s, bar);
      ungrip(s, r, bar);
      s.carrying[r] = rows.element[i];
    } else if (act === A.attach) {
      put(s, bar, rows.element[i]);
      s.carrying[r] = -1;
      s.movesDone += 1;
    } else if (act === A.store) {
      put(s, -rows.a[i] - 1, rows.element[i]);
      s.carrying[r] = -1;
      s.movesDone += 1;
    } else if (act === A.retrieve) {
      take(s, -rows.a[i] - 1);
      s.carrying[r] = rows.element[i];
    }
    if (s.active[r] === i) s.active[r] = -1;
  }
  function applyEvent(s, k) {
    const c = events.code[k], i = c >> 2, phase = c & 3;
    if (phase !== 0) beginRow(s, i);
    if (phase !== 2) endRow(s, i);
  }

  // Plan mode: move m is under way during (m, m + 1); at t = m the first m moves are done.
  function planApply(s, m) {
    take(s, moves.from[m]);
    put(s, moves.to[m], moves.element[m]);
    s.movesDone += 1;
  }

  // The number of timeline steps (events, or moves) done at time t.
  function stepsAt(t) {
    if (!traceMode) return Math.max(0, Math.min(moves.count, Math.floor(t)));
    let lo = 0, hi = events.time.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (events.time[mid] <= t) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  function buildCheckpoints() {
    const s = freshState();
    const total = traceMode ? events.time.length : moves.count;
    const every = traceMode ? CHECKPOINT : 256;
    checkpoints = [copyState(s)];
    for (let k = 0; k < total; ++k) {
      if (traceMode) applyEvent(s, k); else planApply(s, k);
      s.applied = k + 1;
      if ((k + 1) % every === 0) checkpoints.push(copyState(s));
    }
    checkpoints.every = every;
    return s;  // the final state
  }

  // Brings s to time t (from a checkpoint when going back or far ahead).
  function advance(s, t) {
    const target = stepsAt(t);
    const every = checkpoints.every;
    if (target < s.applied || target - s.applied > every) {
      restore(s, checkpoints[Math.floor(target / every)]);
    }
    while (s.applied < target) {
      if (traceMode) applyEvent(s, s.applied); else planApply(s, s.applied);
      s.applied += 1;
    }
    if (!traceMode) {
      const m = target;
      const under = m < moves.count && t > m ? m : -1;
      if (under !== s.moving) s.version += 1;
      s.moving = under;
    }
    s.time = t;
    return s;
  }

  marks.decoded = performance.now();
  if (traceMode) buildEvents(); else {
    duration = moves.count;
    moveEnds = new Float64Array(moves.count);
    for (let m = 0; m < moves.count; ++m) moveEnds[m] = m + 1;
  }
  marks.events = performance.now();
  const finalState = buildCheckpoints();
  const scratch = freshState();
  const live = freshState();

  function stateAt(t) {
    t = Math.max(0, Number(t));
    const s = advance(scratch, t);
    const robots = [];
    for (let r = 0; r < robotCount; ++r) {
      const bar = s.gripNew[r] >= 0 ? s.gripNew[r] : s.gripOld[r];
      const grips = [];
      if (s.gripOld[r] >= 0) grips.push(barName(s.gripOld[r]));
      if (s.gripNew[r] >= 0) grips.push(barName(s.gripNew[r]));
      robots.push({
        id: r,
        bar: s.onStructure[r] && bar >= 0 ? barName(bar) : null,
        node: s.onStructure[r] ? nodeName(s.node[r]) : null,
        carrying: s.carrying[r] >= 0 ? s.carrying[r] : null,
        grips: grips.sort(),
      });
    }
    let present = s.present, stored = s.storedTotal, moving = null;
    if (!traceMode && s.moving >= 0) {
      const m = s.moving;
      present -= moves.from[m] >= 0 ? 1 : 0;
      stored -= moves.from[m] < 0 ? 1 : 0;
      moving = { move: m, element: moves.element[m] };
    }
    return { time: t, mode: traceMode ? 'trace' : 'plan', present_bars: present, stored, moves_done: s.movesDone,
             moving, robots };
  }
  marks.replay = performance.now();

  // ---------------------------------------------------------------- scene
  const COLOURS = {
    side: 0x4a7bb7, diagonal: 0xc89a3c, body: 0x888888, ghost: 0x3cb371, unbuilt: 0xe03c3c, leftover: 0xb03cc0,
    moving: 0xff7f00, path: 0x00b3c4, stored: 0xd2691e, ground: 0xdcdcd4,
  };
  const view = document.getElementById('view');
  const message = document.getElementById('message');
  function showMessage(text) { message.textContent = text; message.hidden = false; }

  let now = 0, playing = false, dirty = true, lastFrame = null, drawnVersion = -1, frames = 0;
  let renderer = null;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true });
  } catch (e) {
    showMessage('This browser cannot draw WebGL, so the 3D view is off (' + e.message + '). The timeline, ' +
                'the slider and window.trussmorph still work.');
  }
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f0);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 5000);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(0.4, -0.7, 1);
  scene.add(sun);

  const pos = (n, v) => v.set(xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]);
  const box = new THREE.Box3();
  const tmp = new THREE.Vector3();
  for (let n = 0; n < nodeCount; ++n) box.expandByPoint(pos(n, tmp));
  if (box.isEmpty()) box.expandByPoint(tmp.set(0, 0, 0));
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3());
  const span = Math.max(size.x, size.y, size.z, 2);

  // Depot: a row of parking spots on the ground in front of the structure (min y - 2).
  const depotPerRow = Math.max(1, Math.ceil(size.x / 0.6) + 1);
  function depotSpot(r, v) {
    return v.set(box.min.x + (r % depotPerRow) * 0.6, box.min.y - 2 - Math.floor(r / depotPerRow) * 0.8, 0);
  }

  const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(size.x + 6, size.y + 6 + 2 * Math.ceil(robotCount / depotPerRow)),
                                new THREE.MeshLambertMaterial({ color: COLOURS.ground }));
  ground.position.set(centre.x, centre.y - Math.ceil(robotCount / depotPerRow), -0.02);
  scene.add(ground);

  // A bar's transform: a unit cylinder along y, moved to the bar and scaled to radius r.
  const UP = new THREE.Vector3(0, 1, 0);
  const mA = new THREE.Vector3(), mB = new THREE.Vector3(), mDir = new THREE.Vector3(), mMid = new THREE.Vector3();
  const mQ = new THREE.Quaternion(), mS = new THREE.Vector3();
  function segmentMatrix(p, q, radius, out, length) {
    mDir.subVectors(q, p);
    const len = mDir.length();
    mMid.addVectors(p, q).multiplyScalar(0.5);
    mQ.setFromUnitVectors(UP, mDir.multiplyScalar(1 / len));
    mS.set(radius, length === undefined ? len : length, radius);
    return out.compose(mMid, mQ, mS);
  }
  const barMatrices = new Float32Array(barCount * 16);
  const mat = new THREE.Matrix4();
  for (let l = 0; l < barCount; ++l) {
    segmentMatrix(pos(ends[2 * l], mA), pos(ends[2 * l + 1], mB), 1, mat);
    mat.toArray(barMatrices, 16 * l);
  }
  const cylinder = new THREE.CylinderBufferGeometry(1, 1, 1, 8, 1);
  const RADIUS = { side: 0.045, diagonal: 0.035, ghost: 0.02 };
  const unitBarGeometry = (radius) => {
    const g = cylinder.clone();
    g.scale(radius, 1, radius);
    return g;
  };
  function instanced(radius, colour, capacity, opacity) {
    const material = opacity === undefined ? new THREE.MeshLambertMaterial({ color: colour })
      : new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity, depthWrite: false });
    const mesh = new THREE.InstancedMesh(unitBarGeometry(radius), material, Math.max(1, capacity));
    mesh.frustumCulled = false;  // r111 bounds an InstancedMesh by its geometry alone
    mesh.count = 0;
    scene.add(mesh);
    return mesh;
  }
  // Final-state roles: leftover (present at the end, not a target bar), unbuilt (target bar empty at the end).
  const leftover = new Uint8Array(barCount), unbuilt = new Uint8Array(barCount);
  for (let l = 0; l < barCount; ++l) {
    if (finalState.elementAt[l] >= 0 && !isTarget[l]) leftover[l] = 1;
    if (finalState.elementAt[l] < 0 && isTarget[l]) unbuilt[l] = 1;
  }
  const layers = {
    side: instanced(RADIUS.side, COLOURS.side, barCount),
    diagonal: instanced(RADIUS.diagonal, COLOURS.diagonal, barCount),
    body: instanced(RADIUS.diagonal, COLOURS.body, barCount),
    leftover: instanced(RADIUS.side, COLOURS.leftover, barCount),
    ghost: instanced(RADIUS.ghost, COLOURS.ghost, targetBars.length, 0.35),
    unbuilt: instanced(RADIUS.side, COLOURS.unbuilt, targetBars.length, 0.45),
  };
  let showGhost = true;

  const storedMesh = new THREE.InstancedMesh(new THREE.SphereBufferGeometry(1, 10, 8),
                                             new THREE.MeshLambertMaterial({ color: COLOURS.stored }), Math.max(1, nodeCount));
  storedMesh.frustumCulled = false;
  storedMesh.count = 0;
  scene.add(storedMesh);

  function drawBars(s) {
    const put16 = (mesh, l) => { mesh.instanceMatrix.array.set(barMatrices.subarray(16 * l, 16 * l + 16), 16 * mesh.count); mesh.count += 1; };
    for (const k of Object.keys(layers)) layers[k].count = 0;
    const hidden = !traceMode && s.moving >= 0 ? moves.from[s.moving] : -1;
    for (let l = 0; l < barCount; ++l) {
      if (s.elementAt[l] >= 0 && l !== hidden) {
        if (leftover[l]) put16(layers.leftover, l);
        else { const t = barType(l); put16(t === 1 ? layers.side : t === 2 ? layers.diagonal : layers.body, l); }
      } else if (isTarget[l]) {
        if (unbuilt[l]) put16(layers.unbuilt, l); else if (showGhost) put16(layers.ghost, l);
      }
    }
    for (const k of Object.keys(layers)) layers[k].instanceMatrix.needsUpdate = true;
    storedMesh.count = 0;
    for (let n = 0; n < nodeCount; ++n) {
      let c = s.stored[n];
      if (!traceMode && s.moving >= 0 && moves.from[s.moving] === -n - 1) c -= 1;
      if (c <= 0) continue;
      const r = 0.08 + 0.05 * Math.sqrt(c);
      mat.compose(pos(n, mA), mQ.set(0, 0, 0, 1), mS.set(r, r, r));
      mat.toArray(storedMesh.instanceMatrix.array, 16 * storedMesh.count);
      storedMesh.count += 1;
    }
    storedMesh.instanceMatrix.needsUpdate = true;
  }

  // The element under way in plan mode, and its path (as the paper's figure 9 draws it).
  const movingMaterial = new THREE.MeshLambertMaterial({ color: COLOURS.moving });
  const movingMesh = new THREE.Mesh(unitBarGeometry(0.06), movingMaterial);
  movingMesh.matrixAutoUpdate = false;
  movingMesh.visible = false;
  scene.add(movingMesh);
  let longestPath = 0;
  for (let m = 0; m < moves.count; ++m) longestPath = Math.max(longestPath, moves.pathStart[m + 1] - moves.pathStart[m]);
  const pathMesh = instanced(0.06, COLOURS.path, longestPath + 1, 0.8);

  function locationPoint(where, v) {
    if (where < 0) return pos(-where - 1, v);
    pos(ends[2 * where], mA); pos(ends[2 * where + 1], mB);
    return v.addVectors(mA, mB).multiplyScalar(0.5);
  }
  function drawPlanMove(s, t) {
    const m = s.moving;
    movingMesh.visible = m >= 0;
    pathMesh.count = 0;
    if (m < 0) return;
    const f = t - m;
    const first = moves.pathStart[m], last = moves.pathStart[m + 1];
    const pts = [];
    pts.push(locationPoint(moves.from[m], new THREE.Vector3()));
    for (let k = first; k < last; ++k) pts.push(pos(moves.path[k], new THREE.Vector3()));
    pts.push(locationPoint(moves.to[m], new THREE.Vector3()));
    for (let k = 1; k < pts.length; ++k) {
      if (pts[k].distanceToSquared(pts[k - 1]) === 0) continue;
      segmentMatrix(pts[k - 1], pts[k], 1, mat).toArray(pathMesh.instanceMatrix.array, 16 * pathMesh.count);
      pathMesh.count += 1;
    }
    pathMesh.instanceMatrix.needsUpdate = true;
    // Travel along the polyline by arc length.
    let total = 0;
    for (let k = 1; k < pts.length; ++k) total += pts[k].distanceTo(pts[k - 1]);
    let goal = f * total, k = 1;
    while (k < pts.length - 1 && goal > pts[k].distanceTo(pts[k - 1])) { goal -= pts[k].distanceTo(pts[k - 1]); ++k; }
    const seg = pts[k].distanceTo(pts[k - 1]);
    const at = seg > 0 ? new THREE.Vector3().lerpVectors(pts[k - 1], pts[k], goal / seg) : pts[k].clone();
    const dir = seg > 0 ? new THREE.Vector3().subVectors(pts[k], pts[k - 1]).normalize() : new THREE.Vector3(1, 0, 0);
    segmentMatrix(mA.copy(at).addScaledVector(dir, -0.4), mB.copy(at).addScaledVector(dir, 0.4), 1, movingMesh.matrix);
  }

  // Robots: two halves and a hinge, one colour each; the carried element beside them in the pod.
  const robotParts = [];
  const halfGeometry = new THREE.BoxBufferGeometry(1, 1, 1);
  const hingeGeometry = new THREE.SphereBufferGeometry(0.09, 12, 8);
  const robotColour = (r) => new THREE.Color().setHSL((r * 0.618034) % 1, 0.75, 0.45);
  for (let r = 0; r < robotCount; ++r) {
    const colour = robotColour(r);
    const material = new THREE.MeshLambertMaterial({ color: colour });
    const parts = {
      hinge: new THREE.Mesh(hingeGeometry, material),
      held: new THREE.Mesh(halfGeometry, material),
      free: new THREE.Mesh(halfGeometry, material),
      pod: new THREE.Mesh(unitBarGeometry(0.05), movingMaterial),
    };
    for (const p of Object.values(parts)) { p.matrixAutoUpdate = false; scene.add(p); }
    parts.hinge.matrixAutoUpdate = true;
    robotParts.push(parts);
  }
  const hinges = robotParts.map(() => new THREE.Vector3());
  const vP = new THREE.Vector3(), vD = new THREE.Vector3(), vF = new THREE.Vector3(), vO = new THREE.Vector3();
  const HALF = 0.42;
  function awayAlong(bar, node, v) {  // unit vector from `node` along `bar`
    const p = ends[2 * bar], q = ends[2 * bar + 1];
    pos(p === node ? q : p, v).sub(pos(node, mA));
    return v.normalize();
  }
  function halfMatrix(from, dir, offset, out) {
    mA.copy(from).add(offset);
    mB.copy(mA).addScaledVector(dir, HALF);
    mDir.subVectors(mB, mA).normalize();
    mQ.setFromUnitVectors(UP, mDir);
    return out.compose(mMid.addVectors(mA, mB).multiplyScalar(0.5), mQ, mS.set(0.1, HALF, 0.1));
  }
  function perpendicular(d, v) {
    v.set(0, 0, 1).cross(d);
    if (v.lengthSq() < 1e-6) v.set(1, 0, 0).cross(d);
    return v.normalize().multiplyScalar(0.08);
  }
  function drawRobots(s, t) {
    for (let r = 0; r < robotCount; ++r) {
      const parts = robotParts[r];
      const row = s.active[r];
      const f = row >= 0 ? Math.min(1, Math.max(0, (t - rows.start[row]) / (rows.end[row] - rows.start[row]))) : 0;
      if (!s.onStructure[r]) {
        depotSpot(r, vP).setZ(0.06);
        parts.hinge.position.copy(vP);
        vD.set(1, 0, 0);
        vO.set(0, 0, 0);
        halfMatrix(vP, vD, vO, parts.held.matrix);
        halfMatrix(vP, vF.set(-1, 0, 0), vO, parts.free.matrix);
      } else {
        const held = s.gripOld[r];
        const node = s.node[r];
        pos(node, vP);
        if (row >= 0 && rows.action[row] === A.translate) vP.lerp(pos(rows.b[row], vF), f);
        awayAlong(held, node, vD);
        if (row >= 0 && rows.action[row] === A.translate) vD.copy(pos(rows.b[row], vF).sub(pos(node, mA)).normalize());
        perpendicular(vD, vO);
        parts.hinge.position.copy(vP);
        halfMatrix(vP, vD, vO, parts.held.matrix);
        // The free half: on the second gripped bar, swinging towards a step's bar, or resting.
        if (s.gripNew[r] >= 0) awayAlong(s.gripNew[r], node, vF);
        else if (s.freeBar[r] >= 0) awayAlong(s.freeBar[r], node, vF);
        else vF.copy(vD).negate();
        if (row >= 0 && (rows.action[row] === A.step || rows.action[row] === A.attach) && rowBar[row] >= 0) {
          awayAlong(rowBar[row], node, mDir);
          vF.lerp(mDir, rows.action[row] === A.step ? f : 1).normalize();
        }
        halfMatrix(vP, vF, vO, parts.free.matrix);
      }
      hinges[r].copy(vP);
      parts.pod.visible = s.carrying[r] >= 0;
      if (parts.pod.visible) {
        mA.copy(vP).addScaledVector(vO, -2).addScaledVector(vD, 0.02);
        mB.copy(mA).addScaledVector(vD, 0.6);
        segmentMatrix(mA, mB, 1, parts.pod.matrix);
      }
      parts.held.matrixWorldNeedsUpdate = parts.free.matrixWorldNeedsUpdate = parts.pod.matrixWorldNeedsUpdate = true;
    }
  }

  // ---------------------------------------------------------------- camera, picking
  let controls = null;
  function frameCamera() {
    camera.position.set(centre.x + 0.7 * span, centre.y - 1.25 * span, centre.z + 0.75 * span);
    camera.lookAt(centre);
    if (controls) { controls.target.copy(centre); controls.update(); }
  }
  if (renderer) {
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    view.appendChild(renderer.domElement);
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.enableKeys = false;
    controls.addEventListener('change', () => { dirty = true; });
  }
  frameCamera();

  const info = document.getElementById('info');
  const raycaster = new THREE.Raycaster();
  const ndc = new THREE.Vector2();
  function describeElement(e) {
    const list = movesOfElement.get(e) || [];
    return 'element ' + e + (list.length ? ', move' + (list.length > 1 ? 's ' : ' ') + list.map((m) => '#' + m).join(' ')
      : ', not moved');
  }
  function describeMove(m) {
    const where = (l) => (l >= 0 ? 'bar ' + barName(l) : 'node ' + nodeName(-l - 1));
    return 'move #' + m + ': ' + describeElement(moves.element[m]).split(',')[0] + ' from ' + where(moves.from[m]) +
      ' to ' + where(moves.to[m]) + ', ' + Math.max(0, moves.pathStart[m + 1] - moves.pathStart[m] - 1) + ' hops';
  }
  function pick(clientX, clientY) {
    const rect = renderer.domElement.getBoundingClientRect();
    ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const ray = raycaster.ray;
    let best = null, bestDepth = Infinity;
    for (let r = 0; r < robotCount; ++r) {
      if (ray.distanceSqToPoint(hinges[r]) < 0.04) {
        const depth = tmp.subVectors(hinges[r], ray.origin).dot(ray.direction);
        if (depth < bestDepth) { bestDepth = depth; best = { robot: r }; }
      }
    }
    if (!best) {
      const onRay = new THREE.Vector3(), onBar = new THREE.Vector3();
      for (let l = 0; l < barCount; ++l) {
        if (live.elementAt[l] < 0 && !(isTarget[l] && showGhost)) continue;
        pos(ends[2 * l], mA); pos(ends[2 * l + 1], mB);
        if (ray.distanceSqToSegment(mA, mB, onRay, onBar) < 0.01) {
          const depth = onRay.sub(ray.origin).length() - (live.elementAt[l] >= 0 ? 0.5 : 0);  // prefer present bars
          if (depth < bestDepth) { bestDepth = depth; best = { bar: l }; }
        }
      }
    }
    if (!best) { info.hidden = true; return; }
    const lines = [];
    if (best.robot !== undefined) {
      const r = best.robot;
      lines.push('robot ' + r);
      if (!live.onStructure[r]) lines.push('in the depot');
      else {
        lines.push('hinge at (' + nodeName(live.node[r]) + ')');
        lines.push('grips ' + [live.gripOld[r], live.gripNew[r]].filter((l) => l >= 0).map(barName).join(', '));
      }
      if (live.carrying[r] >= 0) lines.push('carrying ' + describeElement(live.carrying[r]));
      const row = live.active[r];
      if (row >= 0) lines.push(ACTIONS[rows.action[row]] + ' ' + rows.start[row] + ' - ' + rows.end[row] + ' s (CSV line ' + (row + 2) + ')');
    } else {
      const l = best.bar, t = barType(l);
      lines.push('bar ' + barName(l) + ' (' + (t === 1 ? 'side' : t === 2 ? 'diagonal' : 'body diagonal') + ')');
      lines.push(live.elementAt[l] >= 0 ? describeElement(live.elementAt[l]) : 'empty');
      lines.push((isTarget[l] ? 'a target bar' : 'not a target bar') + (unbuilt[l] ? ', unbuilt at the end' : '') +
                 (leftover[l] ? ', a leftover at the end' : ''));
      for (let m = 0; m < moves.count; ++m) if (moves.to[m] === l || moves.from[m] === l) lines.push(describeMove(m));
    }
    info.textContent = lines.join('\n');
    info.hidden = false;
  }
  if (renderer) {
    let down = null;
    renderer.domElement.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    renderer.domElement.addEventListener('pointerup', (e) => {
      if (down && Math.abs(e.clientX - down[0]) + Math.abs(e.clientY - down[1]) < 5) pick(e.clientX, e.clientY);
      down = null;
    });
  }

  // ---------------------------------------------------------------- timeline strip (Gantt)
  const gantt = document.getElementById('gantt');
  const ganttImage = document.createElement('canvas');
  const ACTION_COLOURS = {
    start: '#999', rotate: '#b39ddb', step: '#7e57c2', grip: '#bdbdbd', release: '#e0e0e0', translate: '#42a5f5',
    detach: '#ef6c00', attach: '#2e7d32', store: '#8d6e63', retrieve: '#a1887f', wait: '#f5f5f5',
  };
  function drawGanttImage() {
    const width = Math.max(1, gantt.clientWidth);
    const lanes = traceMode ? robotCount : 1;
    const lane = Math.max(1, Math.min(14, Math.floor(160 / lanes)));
    const height = lanes * lane + 4;
    gantt.style.height = height + 'px';
    gantt.width = ganttImage.width = width;
    gantt.height = ganttImage.height = height;
    const g = ganttImage.getContext('2d');
    g.fillStyle = '#fff';
    g.fillRect(0, 0, width, height);
    const x = (t) => (duration > 0 ? (t / duration) * width : 0);
    if (traceMode) {
      for (let i = 0; i < rows.count; ++i) {
        const act = ACTIONS[rows.action[i]];
        if (act === 'wait' || rows.end[i] <= rows.start[i]) continue;
        g.fillStyle = ACTION_COLOURS[act];
        const x0 = x(rows.start[i]);
        g.fillRect(x0, 2 + rows.robot[i] * lane, Math.max(1, x(rows.end[i]) - x0), Math.max(1, lane - 1));
      }
    } else {
      for (let m = 0; m < moves.count; ++m) {
        g.fillStyle = moves.to[m] < 0 || moves.from[m] < 0 ? ACTION_COLOURS.store : (m % 2 ? ACTION_COLOURS.translate : '#1e88e5');
        g.fillRect(x(m), 2, Math.max(1, x(m + 1) - x(m)), lane);
      }
    }
  }
  function drawGantt(t) {
    const g = gantt.getContext('2d');
    g.drawImage(ganttImage, 0, 0);
    const cx = duration > 0 ? (t / duration) * gantt.width : 0;
    g.fillStyle = '#d00';
    g.fillRect(Math.round(cx) - 1, 0, 2, gantt.height);
  }
  gantt.addEventListener('click', (e) => {
    const rect = gantt.getBoundingClientRect();
    seek(((e.clientX - rect.left) / rect.width) * duration);
  });

  // ---------------------------------------------------------------- controls and the loop
  const slider = document.getElementById('slider');
  const clock = document.getElementById('clock');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  slider.max = String(duration);
  const SPEEDS = [0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000];
  for (const v of SPEEDS) {
    const o = document.createElement('option');
    o.value = String(v);
    o.textContent = v + (traceMode ? ' s/s' : ' moves/s');
    speedSelect.appendChild(o);
  }
  const wanted = duration / 60;  // the whole replay in about a minute
  speedSelect.value = String(SPEEDS.reduce((a, b) => (Math.abs(b - wanted) < Math.abs(a - wanted) ? b : a)));

  function seek(t) {
    now = Math.max(0, Math.min(duration, Number(t) || 0));
    dirty = true;
    if (!playing) render();
    return now;
  }
  function setPlaying(on) {
    playing = on && duration > 0;
    if (playing && now >= duration) now = 0;
    playButton.textContent = playing ? 'Pause' : 'Play';
    lastFrame = null;
    if (playing) requestAnimationFrame(tick);
  }
  function stepMove(direction) {
    if (direction > 0) {
      const next = moveEnds.find((x) => x > now + 1e-9);
      seek(next === undefined ? duration : next);
    } else {
      let prev = 0;
      for (const x of moveEnds) if (x < now - 1e-9) prev = x;
      seek(prev);
    }
  }
  function changeSpeed(by) {
    const i = Math.max(0, Math.min(SPEEDS.length - 1, SPEEDS.indexOf(Number(speedSelect.value)) + by));
    speedSelect.value = String(SPEEDS[i]);
  }
  playButton.addEventListener('click', () => setPlaying(!playing));
  document.getElementById('prev').addEventListener('click', () => stepMove(-1));
  document.getElementById('next').addEventListener('click', () => stepMove(1));
  slider.addEventListener('input', () => seek(Number(slider.value)));
  const legend = document.getElementById('legend');
  document.getElementById('help').addEventListener('click', () => { legend.hidden = !legend.hidden; });
  window.addEventListener('keydown', (e) => {
    if (e.target && e.target.tagName === 'SELECT') return;
    const key = e.key;
    if (key === ' ') { setPlaying(!playing); e.preventDefault(); } else if (key === 'ArrowRight') stepMove(1);
    else if (key === 'ArrowLeft') stepMove(-1);
    else if (key === '+' || key === '=') changeSpeed(1);
    else if (key === '-') changeSpeed(-1);
    else if (key === 'Home') seek(0);
    else if (key === 'End') seek(duration);
    else if (key === 'g' || key === 'G') { showGhost = !showGhost; drawnVersion = -1; dirty = true; render(); }
    else if (key === 'f' || key === 'F') { frameCamera(); dirty = true; render(); }
    else if (key === 'h' || key === 'H' || key === '?') legend.hidden = !legend.hidden;
    else if (key === 'Escape') { info.hidden = true; legend.hidden = true; }
  });

  function resize() {
    if (renderer) {
      const w = Math.max(1, view.clientWidth), h = Math.max(1, view.clientHeight);
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
    drawGanttImage();
    dirty = true;
    render();
  }
  window.addEventListener('resize', resize);

  const format = (t) => (traceMode ? t.toFixed(1) + ' s' : t.toFixed(2));
  function render() {
    advance(live, now);
    if (live.version !== drawnVersion) { drawBars(live); drawnVersion = live.version; }
    if (traceMode) drawRobots(live, now); else drawPlanMove(live, now);
    slider.value = String(now);
    clock.textContent = 't = ' + format(now) + ' / ' + format(duration) + '   moves done ' + live.movesDone + ' / ' + moves.count;
    drawGantt(now);
    if (renderer) { controls.update(); renderer.render(scene, camera); frames += 1; }
    dirty = false;
  }
  function tick(stamp) {
    if (!playing) return;
    if (lastFrame !== null) now = Math.min(duration, now + ((stamp - lastFrame) / 1000) * Number(speedSelect.value));
    lastFrame = stamp;
    render();
    if (now >= duration) setPlaying(false); else requestAnimationFrame(tick);
  }
  (function idle() {  // camera moves while paused
    if (dirty && !playing) render();
    requestAnimationFrame(idle);
  })();

  // ---------------------------------------------------------------- header, legend
  const summary = plan.summary;
  document.getElementById('title').textContent = raw.title;
  document.getElementById('summary').textContent = (traceMode ? 'trace: ' + robotCount + ' robot(s), ' + rows.count +
    ' rows, makespan ' + duration.toFixed(1) + ' s; ' : 'plan: ') + moves.count + ' moves, ' + summary.moving + ' elements moved, ' +
    summary.cost + ' hops, ' + summary.queued + ' queued, ' + summary.parked + ' parked, ' + summary.leftover + ' leftover, ' + summary.unbuilt + ' unbuilt';
  const swatch = (c) => '<span class="swatch" style="background:#' + c.toString(16).padStart(6, '0') + '"></span>';
  legend.innerHTML = '<b>Keys</b><table>' +
    [['Space', 'play / pause'], ['Left / Right', 'previous / next move'], ['- / +', 'slower / faster'],
     ['Home / End', 'start / end'], ['G', 'target ghost on / off'], ['F', 'frame the structure'],
     ['H or ?', 'this help'], ['Esc', 'close panels'], ['drag / right-drag / wheel', 'orbit / pan / zoom'],
     ['click', 'a bar or a robot: its id, element, move']].map(([k, v]) => '<tr><td><b>' + k + '</b></td><td>' + v + '</td></tr>').join('') +
    '</table><b>Colours</b><table>' +
    [[COLOURS.side, 'side bar'], [COLOURS.diagonal, 'face diagonal'], [COLOURS.ghost, 'target bar still empty (ghost)'],
     [COLOURS.unbuilt, 'target bar left unbuilt at the end'], [COLOURS.leftover, 'leftover: ends away from the target'],
     [COLOURS.moving, 'element under way / in a pod'], [COLOURS.path, 'its path (plan mode)'],
     [COLOURS.stored, 'elements stored at a node (size: count)']].map(([c, v]) => '<tr><td>' + swatch(c) + '</td><td>' + v + '</td></tr>').join('') +
    '</table>' + (traceMode ? '<p>Robots: one colour each; hinge ball, the half on its bar, the free half. Robots in the depot stand in a row in front of the structure.</p><b>Timeline</b><table>' +
      Object.entries(ACTION_COLOURS).map(([a, c]) => '<tr><td><span class="swatch" style="background:' + c + '"></span></td><td>' + a + '</td></tr>').join('') + '</table>' : '');

  window.trussmorph = {
    mode: traceMode ? 'trace' : 'plan',
    duration: () => duration,
    seek,
    stateAt,
    time: () => now,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
  };

  marks.scene = performance.now();
  resize();
  const params = new URLSearchParams(window.location.search);
  if (params.has('t')) seek(Number(params.get('t')));
  if (params.has('legend')) legend.hidden = false;
  const loadMs = performance.now();

  // ---------------------------------------------------------------- self-test for headless browsers
  if (params.has('selftest')) {
    const times = params.has('times') ? params.get('times').split(',').filter((x) => x !== '').map(Number) : [];
    const report = { mode: window.trussmorph.mode, duration, rows: traceMode ? rows.count : 0, robots: robotCount,
                     bars: barCount, loadMs, marks, webgl: renderer !== null };
    try {
      report.states = times.map(stateAt);
      const before = performance.now();
      for (const t of times) seek(t);  // draws each sampled instant, so drawing errors show up here
      report.frameMs = times.length ? (performance.now() - before) / times.length : 0;
      seek(0);
    } catch (e) {
      pageErrors.push('selftest: ' + e.message);
    }
    report.frames = frames;
    report.resources = performance.getEntriesByType('resource').map((r) => r.name);
    report.errors = pageErrors;
    const out = document.getElementById('selftest');
    out.textContent = JSON.stringify(report);
  }
})();
