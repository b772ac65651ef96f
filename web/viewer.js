// The plan viewer that `sda view` inlines into its page, after three.js (global THREE) and the
// report (JSON in <script id="report">). No network, no modules: it runs from a file:// URL.
// window.sdaViewer is what the browser tests (tests/browser) drive and read.
(function () {
  'use strict';
  const report = JSON.parse(document.getElementById('report').textContent);
  const scene = report.scene;
  const canvas = document.getElementById('view');

  // --- three.js scene, z up as in the scene files -------------------------------------------
  const renderer = new THREE.WebGLRenderer({canvas, antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const world = new THREE.Scene();
  world.background = new THREE.Color(0xf4f5f7);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  world.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 0.9));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(-2, -1.5, 4);
  world.add(sun);

  const wsMin = new THREE.Vector3(...scene.workspace.min);
  const wsMax = new THREE.Vector3(...scene.workspace.max);
  const centre = wsMin.clone().add(wsMax).multiplyScalar(0.5);
  const extent = wsMax.clone().sub(wsMin);
  const reach = Math.max(extent.x, extent.y, extent.z);

  function quaternionFromRpy(rpyDeg) {
    const r = rpyDeg.map((d) => (d * Math.PI) / 180);
    // Scene files use roll-pitch-yaw about fixed x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll).
    return new THREE.Quaternion().setFromEuler(new THREE.Euler(r[0], r[1], r[2], 'ZYX'));
  }
  function placeAt(object, pose) {
    object.position.set(...pose.xyz);
    object.quaternion.copy(quaternionFromRpy(pose.rpy_deg));
  }
  function meshGeometry(mesh) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(mesh.vertices.flat(), 3));
    g.setIndex(mesh.triangles.flat());
    g.computeVertexNormals();
    return g;
  }
  function geometryOf(g) {
    if (g.box) return new THREE.BoxGeometry(...g.box);
    if (g.cylinder) return new THREE.CylinderGeometry(g.cylinder.radius, g.cylinder.radius, g.cylinder.length, 32).rotateX(Math.PI / 2);
    return meshGeometry(g.mesh);
  }

  // Static environment: planes drawn as squares across the workspace, boxes and meshes as they are.
  for (const part of scene.environment) {
    const g = part.geometry;
    let mesh;
    const material = new THREE.MeshLambertMaterial({color: 0xb9bec7, transparent: true, opacity: 0.55, side: THREE.DoubleSide});
    if (g.plane) {
      const n = new THREE.Vector3(...g.plane.normal).normalize();
      mesh = new THREE.Mesh(new THREE.PlaneGeometry(reach * 1.2, reach * 1.2), material);
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
      mesh.position.copy(centre.clone().sub(n.clone().multiplyScalar(n.dot(centre) - g.plane.offset)));
      material.opacity = n.z > 0.9 ? 0.9 : 0.25;  // floors solid, walls see-through
    } else {
      mesh = new THREE.Mesh(geometryOf(g), material);
      placeAt(mesh, part.pose);
    }
    mesh.name = 'environment:' + part.name;
    world.add(mesh);
  }
  const box = new THREE.Box3(wsMin, wsMax);
  world.add(new THREE.Box3Helper(box, 0x8a94a6));

  // Objects, by name.
  const objects = {};
  for (const o of scene.objects) {
    const mesh = new THREE.Mesh(geometryOf(o.geometry), new THREE.MeshLambertMaterial({color: 0x4caf50}));
    mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry, 30), new THREE.LineBasicMaterial({color: 0x333333})));
    placeAt(mesh, o.pose);
    mesh.name = o.name;
    world.add(mesh);
    objects[o.name] = mesh;
  }
  const gripper = new THREE.Mesh(new THREE.BoxGeometry(...scene.gripper.box), new THREE.MeshLambertMaterial({color: 0x333a45}));
  gripper.visible = false;
  world.add(gripper);

  // --- camera: from the open side, slightly above; drag to orbit, wheel to zoom -------------
  const access = new THREE.Vector3(...scene.access);
  let azimuth = Math.atan2(access.y, access.x) - 0.6, elevation = 0.45, distance = reach * 1.7;
  function placeCamera() {
    camera.position.set(
      centre.x + distance * Math.cos(elevation) * Math.cos(azimuth),
      centre.y + distance * Math.cos(elevation) * Math.sin(azimuth),
      centre.z + distance * Math.sin(elevation));
    camera.lookAt(centre);
  }
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => { drag = {x: e.clientX, y: e.clientY}; });
  window.addEventListener('pointerup', () => { drag = null; });
  window.addEventListener('pointermove', (e) => {
    if (!drag) return;
    azimuth -= (e.clientX - drag.x) * 0.01;
    elevation = Math.max(-0.2, Math.min(1.5, elevation + (e.clientY - drag.y) * 0.01));
    drag = {x: e.clientX, y: e.clientY};
    placeCamera();
  });
  canvas.addEventListener('wheel', (e) => { e.preventDefault(); distance *= e.deltaY > 0 ? 1.1 : 0.9; placeCamera(); }, {passive: false});
  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);

  // --- playback ----------------------------------------------------------------------------
  const sequenceSelect = document.getElementById('sequence');
  const slider = document.getElementById('time');
  const playButton = document.getElementById('play');
  const clock = document.getElementById('clock');
  const stepList = document.getElementById('steps');
  // The ranked sequences; with none, the partial plan: the most that can be taken out.
  const partial = !report.ranked.length && report.partial ? report.partial : null;
  const sequences = partial ? [partial] : report.ranked;
  sequences.forEach((r, i) => {
    const option = document.createElement('option');
    option.value = i;
    const label = partial ? 'the most that can be taken out: ' : i === 0 ? 'best: ' : i === 1 ? 'runner-up: ' : '#' + (i + 1) + ': ';
    option.textContent = label + r.order.join(' → ') + '  (' + r.cost.toFixed(4) + ')';
    sequenceSelect.appendChild(option);
  });
  let sequence = 0, step = 0, time = 0, playing = false;

  function currentSteps() { return sequences.length ? sequences[sequence].steps : []; }
  function trajectory() { const s = currentSteps()[step]; return s && s.trajectory; }
  function duration() {
    const t = trajectory();
    if (!t) return 0;
    const first = Object.values(t.objects)[0] || [];
    return Math.max(0, (first.length / 7 - 1) * t.interval);
  }
  // Taken out by the robot, or fallen out of the workspace (finite drops), before this step.
  function removedBefore(stepIndex) {
    return currentSteps().slice(0, stepIndex).flatMap((s) => [s.object].concat((s.dropped || []).map((d) => d.object)));
  }
  function poseAt(flat, interval, t) {
    const samples = flat.length / 7;
    const i = Math.max(0, Math.min(samples - 1, Math.round(t / interval)));
    const o = i * 7;
    return {p: new THREE.Vector3(flat[o], flat[o + 1], flat[o + 2]), q: new THREE.Quaternion(flat[o + 4], flat[o + 5], flat[o + 6], flat[o + 3])};
  }
  // Green at rest, yellow at 2 cm, red from 5 cm: how far a passive object has been moved.
  function displacementColour(d) {
    const c = new THREE.Color();
    if (d < 0.02) c.setRGB(0.30 + 0.65 * (d / 0.02), 0.69, 0.31 - 0.2 * (d / 0.02));
    else c.setRGB(0.95, 0.69 * (1 - Math.min(1, (d - 0.02) / 0.03)), 0.11);
    return c;
  }

  function show() {
    const steps = currentSteps();
    const s = steps[step];
    const gone = new Set(removedBefore(step));
    const t = trajectory();
    for (const [name, mesh] of Object.entries(objects)) {
      mesh.visible = !gone.has(name);
      if (!mesh.visible) continue;
      const flat = t && t.objects[name];
      if (flat) {
        const now = poseAt(flat, t.interval, time);
        mesh.position.copy(now.p);
        mesh.quaternion.copy(now.q);
        const start = poseAt(flat, t.interval, 0);
        mesh.material.color = name === (s && s.object) ? new THREE.Color(0x2f6fd6) : displacementColour(now.p.distanceTo(start.p));
      } else {
        mesh.material.color = name === (s && s.object) ? new THREE.Color(0x2f6fd6) : new THREE.Color(0x4caf50);
      }
    }
    gripper.visible = !!(t && t.gripper.length);
    if (gripper.visible) {
      const g = poseAt(t.gripper, t.interval, time);
      gripper.position.copy(g.p);
      gripper.quaternion.copy(g.q);
    }
    slider.max = duration();
    slider.value = time;
    clock.textContent = 'step ' + (step + 1) + '/' + steps.length + '  t = ' + time.toFixed(2) + ' s / ' + duration().toFixed(2) + ' s';
    for (const [i, li] of Array.from(stepList.children).entries()) li.classList.toggle('current', i === step);
    renderer.render(world, camera);
  }

  function listSteps() {
    stepList.innerHTML = '';
    currentSteps().forEach((s, i) => {
      const li = document.createElement('li');
      const costs = s.costs ? ' c_w ' + s.costs.weighted_swept_volume.toFixed(4) + ', shift ' + (s.costs.pose_shift * 1000).toFixed(1) + ' mm' : '';
      const fell = (s.dropped || []).map((d) => '; ' + d.object + ' fell out (' + d.fall_height.toFixed(2) + ' m, drop cost ' + d.cost.toFixed(4) + ')').join('');
      li.textContent = s.object + ': ' + (s.simulated ? s.status + costs + fell + (s.trajectory ? '' : ' (no trajectory recorded)') : 'last object, nothing left to disturb');
      li.addEventListener('click', () => { step = i; time = 0; show(); });
      stepList.appendChild(li);
    });
    if (!partial) return;
    for (const l of partial.left) {  // what stops the rest, not steps: not clickable
      const li = document.createElement('li');
      li.className = 'left';
      li.textContent = l.object + ' left: ' + l.status + (l.message ? ' — ' + l.message : '');
      stepList.appendChild(li);
    }
  }

  let last = null;
  function frame(now) {
    if (playing) {
      if (last !== null) time += (now - last) / 1000;
      if (time >= duration()) {
        if (step + 1 < currentSteps().length) { step += 1; time = 0; } else { time = duration(); playing = false; playButton.textContent = 'play'; }
      }
      show();
    }
    last = now;
    requestAnimationFrame(frame);
  }
  function play() { if (step >= currentSteps().length - 1 && time >= duration()) { step = 0; time = 0; } playing = true; last = null; playButton.textContent = 'pause'; }
  function pause() { playing = false; playButton.textContent = 'play'; show(); }
  playButton.addEventListener('click', () => (playing ? pause() : play()));
  slider.addEventListener('input', () => { time = Number(slider.value); show(); });
  sequenceSelect.addEventListener('change', () => { sequence = Number(sequenceSelect.value); step = 0; time = 0; listSteps(); show(); drawTree(); });

  // --- the search tree ---------------------------------------------------------------------
  const outcomeColours = {
    simulated: '#4caf50', cached: '#5b8def', bound: '#b0b4bb', last: '#d9f0d3',
    active_moved: '#f0a030', out_of_workspace: '#e0453a', planning_failure: '#9b59b6',
    unstable_start: '#8d6e63', simulation_failed: '#555555', gripper_blocked: '#8c6bb1', exceeds_budget: '#b0b4bb',
  };
  function drawTree() {
    const svg = document.getElementById('tree');
    const nodes = report.tree || [];
    const chosen = sequences.length ? sequences[sequence].order : [];
    const onChosen = (path) => path.every((name, i) => chosen[i] === name);
    // Pre-order by path: parents before children, siblings in object order.
    const sorted = nodes.slice().sort((a, b) => {
      for (let i = 0; i < Math.min(a.path.length, b.path.length); ++i) if (a.path[i] !== b.path[i]) return a.path[i] < b.path[i] ? -1 : 1;
      return a.path.length - b.path.length;
    });
    const dx = 14, dy = 46, depth = scene.objects.length;
    const at = new Map([['', {x: dx, y: 18}]]);
    sorted.forEach((n, i) => at.set(n.path.join('\u0001'), {x: dx * (i + 2), y: 18 + dy * n.path.length}));
    const ns = 'http://www.w3.org/2000/svg';
    svg.innerHTML = '';
    svg.setAttribute('width', dx * (sorted.length + 3));
    svg.setAttribute('height', 36 + dy * depth);
    const add = (tag, attrs, parent = svg) => { const e = document.createElementNS(ns, tag); for (const k in attrs) e.setAttribute(k, attrs[k]); parent.appendChild(e); return e; };
    for (const n of sorted) {
      const a = at.get(n.path.slice(0, -1).join('\u0001')), b = at.get(n.path.join('\u0001'));
      if (!a) continue;
      const highlighted = onChosen(n.path);
      add('line', {x1: a.x, y1: a.y, x2: b.x, y2: b.y, stroke: highlighted ? '#1f3f8f' : '#c8ccd2', 'stroke-width': highlighted ? 3 : 1});
    }
    add('circle', {cx: dx, cy: 18, r: 6, fill: '#ffffff', stroke: '#333', class: 'node root'});
    for (const n of sorted) {
      const b = at.get(n.path.join('\u0001'));
      const c = add('circle', {cx: b.x, cy: b.y, r: onChosen(n.path) ? 6 : 4.5, fill: outcomeColours[n.outcome] || '#999', stroke: onChosen(n.path) ? '#1f3f8f' : '#555', 'stroke-width': onChosen(n.path) ? 2 : 0.5, class: 'node ' + n.outcome});
      add('title', {}, c).textContent = n.path.join(' → ') + ': ' + n.outcome + (n.cost === null ? '' : ' (' + n.cost.toFixed(4) + ')');
    }
    const legend = document.getElementById('legend');
    legend.innerHTML = Object.entries(outcomeColours).filter(([k]) => k !== 'exceeds_budget')
      .map(([k, c]) => '<span><i style="background:' + c + '"></i>' + k.replace(/_/g, ' ') + '</span>').join('');
  }

  // --- start ---------------------------------------------------------------------------------
  document.getElementById('title').textContent = scene.name + ' — ' + (report.ranked.length ? report.ranked[0].order.join(' → ')
    : partial ? 'no order empties it; the most that can be taken out: ' + (partial.order.join(' → ') || 'nothing') : 'no finite removal order');
  document.getElementById('description').textContent = scene.description || '';
  resize();
  placeCamera();
  listSteps();
  drawTree();
  show();
  requestAnimationFrame(frame);

  window.sdaViewer = {
    objectNames: () => Object.keys(objects),
    time: () => time,
    step: () => step,
    isPlaying: () => playing,
    play, pause,
    grasp_time: () => { const t = trajectory(); return t ? t.grasp_time : 0; },
    activeObject: () => { const s = currentSteps()[step]; return s ? s.object : null; },
    position: (name) => objects[name].position.toArray(),
    visible: (name) => objects[name].visible,
    treeNodes: () => document.querySelectorAll('#tree circle.node').length,
  };
  window.sdaViewerReady = true;
})();
