// The myospace viewer page (docs/viewer.md). window.MYO_VIEW holds the data of a recorded
// view (mode "recorded": scene, frames, plots) or only the mode "live", in which the page
// takes the scene and frames from the WebSocket of `myospace interactive` and sends the
// user's commands to it. Loads nothing: three.js and OrbitControls are inlined before it.
(function () {
  'use strict';
  var D = window.MYO_VIEW || {};
  var $ = function (id) { return document.getElementById(id); };
  function setState(state, text) {
    document.body.setAttribute('data-state', state);
    $('status').textContent = text;
  }
  window.addEventListener('error', function (e) {
    document.body.setAttribute('data-error', String(e.message));
    setState('error', 'error: ' + e.message);
  });

  var THREE = window.THREE;
  var stage = $('stage');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f4);
  stage.appendChild(renderer.domElement);
  var world = new THREE.Scene();
  var root = new THREE.Group();  // model ground, turned so that "up" (-gravity) is the screen's up
  world.add(root);
  world.add(new THREE.AmbientLight(0xffffff, 0.55));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1, 2, 3);
  world.add(sun);
  var camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);

  var S = null;            // the scene description
  var bodies = [];         // per body index: THREE.Group (0 = ground)
  var bodyMeshes = [];     // meshes for picking, each with userData.body
  var muscles = [];        // per muscle: { material, segments: [mesh] }
  var stations = [], targets = [], arrows = [];
  var unitCylinder = new THREE.CylinderBufferGeometry(1, 1, 1, 10, 1);
  var unitSphere = new THREE.SphereBufferGeometry(1, 16, 12);
  var Y = new THREE.Vector3(0, 1, 0);
  var muscleRadius = 0.004, forceScale = 0.01;

  function resize() {
    var w = stage.clientWidth || 600, h = stage.clientHeight || 400;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', function () { resize(); render(); });

  function material(color, opacity) {
    var m = new THREE.MeshLambertMaterial({ color: color });
    if (opacity < 1) { m.transparent = true; m.opacity = opacity; m.depthWrite = false; }
    return m;
  }
  function placeSegment(mesh, a, b, r) {
    var d = new THREE.Vector3().subVectors(b, a), len = d.length();
    mesh.position.copy(a).addScaledVector(d, 0.5);
    if (len > 1e-9) mesh.quaternion.setFromUnitVectors(Y, d.divideScalar(len));
    mesh.scale.set(r, Math.max(len, 1e-6), r);
  }
  function v3(a, k) { return new THREE.Vector3(a[k], a[k + 1], a[k + 2]); }

  function build(scene) {
    S = scene;
    var scale = S.scale || 0.3;
    muscleRadius = 0.012 * scale;
    // up: -gravity to +y
    var g = new THREE.Vector3(S.gravity[0], S.gravity[1], S.gravity[2]);
    if (g.length() > 0) root.quaternion.setFromUnitVectors(g.clone().normalize().negate(), Y);
    var boneMat = material(0xd8cfb8, 1), jointMat = material(0x8a8170, 1), wrapMat = material(0x66aadd, 0.25);
    S.bodies.forEach(function (b, i) {
      var group = new THREE.Group();
      root.add(group);
      bodies.push(group);
      b.shapes.forEach(function (s) {
        var mesh;
        if (s.kind === 'capsule') {
          mesh = new THREE.Mesh(unitCylinder, boneMat);
          placeSegment(mesh, v3(s.a, 0), v3(s.b, 0), s.r);
          var cap = new THREE.Mesh(unitSphere, boneMat);
          cap.position.copy(v3(s.b, 0));
          cap.scale.setScalar(s.r);
          group.add(cap);
          cap.userData.body = i;
          bodyMeshes.push(cap);
        } else if (s.kind === 'sphere') {
          mesh = new THREE.Mesh(unitSphere, i === 0 ? jointMat : jointMat);
          mesh.position.copy(v3(s.a, 0));
          mesh.scale.setScalar(s.r);
        } else {
          var geometry;
          if (s.kind === 'wrap_cylinder') {
            geometry = new THREE.CylinderBufferGeometry(s.dims[0], s.dims[0], Math.max(s.dims[1], 1e-3), 24, 1, true);
            geometry.rotateX(Math.PI / 2);  // the wrap cylinder's axis is its frame's z
          } else if (s.kind === 'wrap_torus') {
            geometry = new THREE.TorusBufferGeometry(Math.max(s.dims[1], 1e-3), Math.max(s.dims[0], 1e-4), 12, 32);
          } else {
            geometry = new THREE.SphereBufferGeometry(1, 24, 16);
            var r = s.kind === 'wrap_sphere' ? [s.dims[0], s.dims[0], s.dims[0]] : s.dims;
            geometry.scale(r[0], r[1], r[2]);
          }
          mesh = new THREE.Mesh(geometry, wrapMat);
          mesh.position.copy(v3(s.a, 0));
          mesh.quaternion.set(s.quat[0], s.quat[1], s.quat[2], s.quat[3]);
          group.add(mesh);
          return;  // wrap surfaces are not picked
        }
        mesh.userData.body = i;
        group.add(mesh);
        bodyMeshes.push(mesh);
      });
    });
    S.muscles.forEach(function () {
      muscles.push({ material: new THREE.MeshLambertMaterial({ color: 0x0000ff }), segments: [] });
    });
    var stationMat = material(0xe0b000, 1);
    S.stations.forEach(function () {
      var m = new THREE.Mesh(unitSphere, stationMat);
      m.scale.setScalar(0.02 * scale);
      root.add(m);
      stations.push(m);
    });
    S.tasks.forEach(function (t, i) {
      var m = new THREE.Mesh(unitSphere, material(0x22aa22, 0.55));
      m.scale.setScalar(0.045 * scale);
      m.visible = false;
      m.userData.task = i;
      root.add(m);
      targets.push(m);
    });
    var grid = new THREE.GridHelper(10 * scale, 20, 0xbbbbbb, 0xdddddd);
    world.add(grid);
    grid.position.y = -1.5 * scale;
    world.userData.grid = grid;
  }

  function activationColor(a) {
    a = Math.max(0, Math.min(1, a || 0));
    return new THREE.Color(a, 0, 1 - a);  // blue (0) -> red (1)
  }

  var followed = null;  // the root body's last position, when the camera follows it
  function follow(f) {
    var box = $('follow');
    if (!box || !box.checked || f.b.length < 3) { followed = null; return; }
    var p = root.localToWorld(new THREE.Vector3(f.b[0], f.b[1], f.b[2]));
    if (followed) {
      var d = p.clone().sub(followed);
      camera.position.add(d);
      controls.target.add(d);
      controls.update();
    }
    followed = p;
  }
  function applyFrame(f) {
    var b = f.b;
    follow(f);
    for (var i = 1; i < bodies.length; ++i) {
      var k = 7 * (i - 1);
      bodies[i].position.set(b[k], b[k + 1], b[k + 2]);
      bodies[i].quaternion.set(b[k + 3], b[k + 4], b[k + 5], b[k + 6]);
    }
    f.m.forEach(function (pts, i) {
      var mu = muscles[i];
      if (!mu) return;
      mu.material.color.copy(activationColor(f.a[i]));
      var n = pts.length / 3 - 1;
      while (mu.segments.length < n) {
        var mesh = new THREE.Mesh(unitCylinder, mu.material);
        root.add(mesh);
        mu.segments.push(mesh);
      }
      for (var s = 0; s < mu.segments.length; ++s) {
        var seg = mu.segments[s];
        seg.visible = s < n;
        if (s < n) placeSegment(seg, v3(pts, 3 * s), v3(pts, 3 * s + 3), muscleRadius);
      }
    });
    for (var st = 0; st < stations.length; ++st)
      if (f.s.length >= 3 * (st + 1)) stations[st].position.set(f.s[3 * st], f.s[3 * st + 1], f.s[3 * st + 2]);
    targets.forEach(function (m, i) {
      var g = f.g[i];
      var ok = g && g[0] !== null && g[1] !== null && g[2] !== null;
      m.visible = !!ok;
      if (ok && !(dragging && dragging.task === i)) m.position.set(g[0], g[1], g[2]);
    });
    while (arrows.length < f.f.length) {
      var arrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1, 0xcc00cc);
      root.add(arrow);
      arrows.push(arrow);
    }
    arrows.forEach(function (arrow, i) {
      var e = f.f[i];
      arrow.visible = !!e;
      if (!e) return;
      var force = new THREE.Vector3(e[3], e[4], e[5]), len = force.length() * forceScale;
      if (len < 1e-9) { arrow.visible = false; return; }
      force.normalize();
      // the arrow ends at the point it pushes
      arrow.position.set(e[0], e[1], e[2]).addScaledVector(force, -len);
      arrow.setDirection(force);
      arrow.setLength(len, Math.min(0.3 * len, 0.05 * S.scale * 3), Math.min(0.15 * len, 0.03 * S.scale * 3));
    });
  }

  var framed = false;
  function frameCamera(boxFrames) {
    var box = new THREE.Box3();
    boxFrames.forEach(function (f) {
      for (var i = 0; i + 2 < f.b.length; i += 7) box.expandByPoint(new THREE.Vector3(f.b[i], f.b[i + 1], f.b[i + 2]));
      f.m.forEach(function (pts) { for (var k = 0; k + 2 < pts.length; k += 3) box.expandByPoint(v3(pts, k)); });
    });
    box.expandByPoint(new THREE.Vector3(0, 0, 0));
    box.applyMatrix4(root.matrixWorld.clone().makeRotationFromQuaternion(root.quaternion));
    var centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
    size = Math.max(size, 0.2);
    var grid = world.userData.grid;
    if (grid) grid.position.y = box.min.y - 0.02 * size;
    // a planar motion (no depth) is seen face on, a 3D one from three quarters
    var depth = box.getSize(new THREE.Vector3()).z;
    var from = depth < 0.05 * size ? new THREE.Vector3(0.2, 0.15, 1) : new THREE.Vector3(0.9, 0.35, 1);
    camera.position.copy(centre).add(from.normalize().multiplyScalar(2.2 * size));
    camera.near = size / 100;
    camera.far = size * 100;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    framed = true;
  }

  function render() { renderer.render(world, camera); }
  controls.addEventListener('change', render);

  // ---- plots ----
  var plots = [];  // { name, t: [], v: [], canvas }
  function makePlots(list) {
    var holder = $('plots');
    holder.innerHTML = '';
    plots = list.map(function (p) {
      var div = document.createElement('div');
      div.className = 'plot';
      var name = document.createElement('div');
      name.className = 'name';
      name.textContent = p.name;
      var canvas = document.createElement('canvas');
      div.appendChild(name);
      div.appendChild(canvas);
      holder.appendChild(div);
      canvas.addEventListener('click', function (e) {
        if (D.mode !== 'recorded') return;
        var r = canvas.getBoundingClientRect(), x = (e.clientX - r.left) / r.width;
        var t0 = frames[0].t, t1 = frames[frames.length - 1].t;
        playing = false;
        seek(t0 + x * (t1 - t0));
      });
      return { name: p.name, t: p.t || [], v: p.v || [], canvas: canvas };
    });
  }
  function drawPlots(now) {
    plots.forEach(function (p) {
      var c = p.canvas, w = c.clientWidth || 340, h = c.clientHeight || 110;
      if (c.width !== w) c.width = w;
      if (c.height !== h) c.height = h;
      var ctx = c.getContext('2d');
      ctx.clearRect(0, 0, w, h);
      if (p.t.length < 1) return;
      var t0 = p.t[0], t1 = p.t[p.t.length - 1];
      if (D.mode === 'live') { t1 = Math.max(t1, now); t0 = Math.max(t0, t1 - 10); }
      var lo = Infinity, hi = -Infinity;
      for (var i = 0; i < p.v.length; ++i) if (p.t[i] >= t0 && p.v[i] !== null) { lo = Math.min(lo, p.v[i]); hi = Math.max(hi, p.v[i]); }
      if (!(hi > lo)) { var spread = Math.max(Math.abs(lo) * 0.1, 1e-6); hi = lo + spread; lo -= spread; }
      var pad = 14;
      var X = function (t) { return pad + (w - 2 * pad) * (t - t0) / Math.max(t1 - t0, 1e-9); };
      var Yp = function (v) { return h - pad - (h - 2 * pad) * (v - lo) / (hi - lo); };
      ctx.strokeStyle = '#ccc';
      ctx.strokeRect(pad, pad, w - 2 * pad, h - 2 * pad);
      ctx.fillStyle = '#666';
      ctx.font = '10px sans-serif';
      ctx.fillText(hi.toPrecision(3), pad + 3, pad + 11);
      ctx.fillText(lo.toPrecision(3), pad + 3, h - pad - 3);
      ctx.fillText(t0.toFixed(2) + ' s', pad, h - 3);
      ctx.fillText(t1.toFixed(2) + ' s', w - pad - 36, h - 3);
      ctx.strokeStyle = '#1f5fbf';
      ctx.beginPath();
      var started = false;
      for (var k = 0; k < p.t.length; ++k) {
        if (p.t[k] < t0 || p.v[k] === null) continue;
        if (!started) { ctx.moveTo(X(p.t[k]), Yp(p.v[k])); started = true; } else ctx.lineTo(X(p.t[k]), Yp(p.v[k]));
      }
      ctx.stroke();
      ctx.strokeStyle = '#d00';
      ctx.beginPath();
      ctx.moveTo(X(now), pad);
      ctx.lineTo(X(now), h - pad);
      ctx.stroke();
    });
  }

  // ---- recorded playback ----
  var frames = [], playing = false, current = 0, now = 0, speed = 1, lastWall = null;
  function indexAt(t) {
    var lo = 0, hi = frames.length - 1;
    if (t <= frames[0].t) return 0;
    if (t >= frames[hi].t) return hi;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (frames[mid].t <= t) lo = mid; else hi = mid; }
    return lo;
  }
  function showTime(t) {
    $('clock').textContent = 't = ' + t.toFixed(3) + ' s';
  }
  function seek(t) {
    var t0 = frames[0].t, t1 = frames[frames.length - 1].t;
    now = Math.max(t0, Math.min(t1, t));
    current = indexAt(now);
    applyFrame(frames[current]);
    $('slider').value = String(Math.round(1000 * (now - t0) / Math.max(t1 - t0, 1e-9)));
    showTime(now);
    drawPlots(now);
    render();
  }
  function tick(wall) {
    if (playing && lastWall !== null) {
      var t1 = frames[frames.length - 1].t;
      var next = now + speed * (wall - lastWall) / 1000;
      if (next > t1) next = frames[0].t;  // loop
      seek(next);
    }
    lastWall = wall;
    requestAnimationFrame(tick);
  }
  function setPlaying(p) {
    playing = p;
    $('play').textContent = p ? 'Pause' : 'Play';
  }

  function startRecorded() {
    build(D.scene);
    frames = D.frames;
    var maxForce = 0;
    frames.forEach(function (f) { f.f.forEach(function (e) { maxForce = Math.max(maxForce, Math.hypot(e[3], e[4], e[5])); }); });
    forceScale = maxForce > 0 ? 0.5 * S.scale / maxForce : 0.01;
    makePlots(D.plots || []);
    resize();
    root.updateMatrixWorld(true);
    frameCamera([frames[0]]);
    // a model that travels (falls, walks) is followed by the camera
    var first = frames[0].b, last = frames[frames.length - 1].b, travel = 0;
    frames.forEach(function (f) { travel = Math.max(travel, Math.hypot(f.b[0] - first[0], f.b[1] - first[1], f.b[2] - first[2])); });
    $('follow').checked = travel > 0.5 * S.scale;
    $('follow').addEventListener('change', render);
    // the camera was framed on the first frame: following starts from there
    if ($('follow').checked) followed = root.localToWorld(new THREE.Vector3(first[0], first[1], first[2]));
    $('play').addEventListener('click', function () { setPlaying(!playing); });
    $('speed').addEventListener('change', function () { speed = parseFloat($('speed').value) || 1; });
    $('slider').addEventListener('input', function () {
      setPlaying(false);
      var t0 = frames[0].t, t1 = frames[frames.length - 1].t;
      seek(t0 + (t1 - t0) * parseFloat($('slider').value) / 1000);
    });
    var hash = /[#&]t=([0-9.eE+-]+)/.exec(location.hash);
    if (hash) seek(parseFloat(hash[1])); else seek(frames[0].t);
    if (!hash && !/[#&]paused/.test(location.hash)) setPlaying(true);
    $('hint').textContent = 'drag: orbit, wheel: zoom, right drag: pan';
    setState('ready', frames.length + ' frames, t = ' + frames[0].t.toFixed(3) + ' .. ' + frames[frames.length - 1].t.toFixed(3) + ' s');
    requestAnimationFrame(tick);
  }

  // ---- live ----
  var ws = null, dragging = null, paused = false, livePlots = [], lastSent = 0, downAt = null;
  var raycaster = new THREE.Raycaster();
  function pointer(e) {
    var r = renderer.domElement.getBoundingClientRect();
    return new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
  }
  function send(obj) { if (ws && ws.readyState === 1) ws.send(JSON.stringify(obj)); }
  function number(id, fallback) { var v = parseFloat($(id).value); return isFinite(v) ? v : fallback; }
  function sendTarget(final) {
    var t = performance.now();
    if (!final && t - lastSent < 50) return;
    lastSent = t;
    var p = targets[dragging.task].position;
    send({ type: 'target', task: S.tasks[dragging.task].name, x: p.x, y: p.y, z: p.z, duration: number('gdur', 0.3) });
  }
  function onDown(e) {
    if (!S) return;
    downAt = { x: e.clientX, y: e.clientY };
    raycaster.setFromCamera(pointer(e), camera);
    var hits = raycaster.intersectObjects(targets.filter(function (m) { return m.visible; }));
    if (hits.length) {
      var m = hits[0].object;
      var normal = camera.getWorldDirection(new THREE.Vector3());
      dragging = { task: m.userData.task, plane: new THREE.Plane().setFromNormalAndCoplanarPoint(normal, m.getWorldPosition(new THREE.Vector3())) };
      controls.enabled = false;
      e.preventDefault();
    }
  }
  function onMove(e) {
    if (!dragging) return;
    raycaster.setFromCamera(pointer(e), camera);
    var hit = new THREE.Vector3();
    if (raycaster.ray.intersectPlane(dragging.plane, hit)) {
      targets[dragging.task].position.copy(root.worldToLocal(hit));
      sendTarget(false);
      render();
    }
  }
  function onUp(e) {
    if (dragging) {
      sendTarget(true);
      dragging = null;
      controls.enabled = true;
      return;
    }
    if (!downAt || Math.abs(e.clientX - downAt.x) + Math.abs(e.clientY - downAt.y) > 4) return;
    raycaster.setFromCamera(pointer(e), camera);
    var hits = raycaster.intersectObjects(bodyMeshes);
    if (!hits.length || !hits[0].object.userData.body) return;
    var i = hits[0].object.userData.body;
    var local = bodies[i].worldToLocal(hits[0].point.clone());
    send({ type: 'push', body: S.bodies[i].name, point: [local.x, local.y, local.z],
           force: [number('fx', 0), number('fy', 0), number('fz', 0)], duration: number('fdur', 0.1) });
  }

  var latest = null;
  function drawLatest() {
    var msg = latest;
    latest = null;
    if (!msg) return;
    applyFrame(msg.frame);
    root.updateMatrixWorld(true);
    if (!framed) frameCamera([msg.frame]);
    now = msg.frame.t;
    showTime(now);
    $('rtf').textContent = 'real time x ' + (msg.rtf || 0).toFixed(2) + (msg.paused ? ' (paused)' : '');
    drawPlots(now);
    render();
    if (document.body.getAttribute('data-state') !== 'ready') setState('ready', 'connected');
  }

  function startLive() {
    $('live').hidden = false;
    $('play').hidden = true;
    $('slider').hidden = true;
    $('speed').parentNode.hidden = true;
    resize();
    setState('connecting', 'connecting to ' + location.host);
    ws = new WebSocket('ws://' + location.host + '/ws');
    ws.onmessage = function (event) {
      var msg = JSON.parse(event.data);
      if (msg.type === 'scene') {
        if (!S) build(msg.scene);
        forceScale = 0.5 * S.scale / 20;
        livePlots = msg.plots || [];
        makePlots(livePlots.map(function (n) { return { name: n }; }));
        framed = false;
        setState('connected', 'connected');  // "ready" once a frame is drawn
      } else if (msg.type === 'frame') {
        var t = msg.frame.t;
        (msg.p || []).forEach(function (v, i) {
          var p = plots[i];
          if (!p) return;
          if (p.t.length && t < p.t[p.t.length - 1]) { p.t.length = 0; p.v.length = 0; }  // after a reset
          p.t.push(t); p.v.push(v);
          if (p.t.length > 3000) { p.t.splice(0, 1000); p.v.splice(0, 1000); }
        });
        // drawn at the next animation frame, the latest one only (a slow renderer skips frames)
        if (!latest) {
          requestAnimationFrame(drawLatest);
          setTimeout(drawLatest, 100);  // where animation frames are throttled (a hidden page)
        }
        latest = msg;
      } else if (msg.type === 'error') {
        $('message').textContent = msg.message;
      } else if (msg.type === 'status') {
        paused = !!msg.paused;
        $('pause').textContent = paused ? 'Resume' : 'Pause';
        $('message').textContent = msg.message || '';
      }
    };
    ws.onclose = function () { setState('closed', 'disconnected (the server stopped)'); };
    $('pause').addEventListener('click', function () { send({ type: paused ? 'resume' : 'pause' }); });
    $('reset').addEventListener('click', function () { send({ type: 'reset' }); });
    renderer.domElement.addEventListener('pointerdown', onDown, true);
    window.addEventListener('pointermove', onMove);
    window.addEventListener('pointerup', onUp);
    $('hint').textContent = 'drag a green target: move the goal; click a body: push it; drag elsewhere: orbit';
  }

  // for tests that drive the page with mouse events: where a target or a body is on screen
  // (CSS pixels of the page), null when it is not drawn
  function screenOf(object) {
    if (!object || !object.visible) return null;
    var p = object.getWorldPosition(new THREE.Vector3()).project(camera);
    var r = renderer.domElement.getBoundingClientRect();
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
  }
  window.myospaceViewer = {
    targetOnScreen: function (i) { return screenOf(targets[i]); },
    bodyOnScreen: function (i) { return screenOf(bodyMeshes.filter(function (m) { return m.userData.body === i; })[0]); }
  };

  $('title').textContent = D.title || 'myospace';
  if (D.mode === 'live') startLive(); else startRecorded();
})();
