// The graspsynth viewer: shows the binary glTF that `graspsynth export` embedded in the page.
//
// The page's address may carry settings after '#', joined by '&' (what scripts/render.sh uses):
//   grasp=R          show the grasp of rank R (default: the first in the file)
//   view=V           iso (default), front, top or approach (along the grasp's approach direction)
//   hide=A,B         hide parts: clutter, contacts, open, hand, panel
//   samples=M        the object samples (export --samples) coloured by concm (safety) or cylcm
//   all=1            every grasp at once
//   sheet=1          a contact sheet: up to 16 grasps side by side, the hand coloured by outcome
//   selftest=1       check the page from inside (what the browser test reads)
// The status line (#status) and the self-test result (#selftest) are also printed to the console.
(function () {
  'use strict';

  var settings = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (pair) {
    if (!pair) return;
    var at = pair.indexOf('=');
    settings[at < 0 ? pair : pair.slice(0, at)] = at < 0 ? '1' : decodeURIComponent(pair.slice(at + 1));
  });
  var hidden = (settings.hide || '').split(',').filter(Boolean);

  var OUTCOME_COLOURS = {
    ok: 0x2e9d4f, obstacle_collision: 0xd62728, start_in_collision: 0x8c1c13, not_force_closure: 0xff9f1c,
    too_few_contacts: 0xb8860b, not_validated: 0x7f7f7f
  };

  function status(text) {
    document.getElementById('status').textContent = text;
    console.log('graspsynth-viewer: ' + text);
  }

  function decodeModel() {
    var text = document.getElementById('model').textContent.trim();
    var bytes = atob(text);
    var buffer = new Uint8Array(bytes.length);
    for (var i = 0; i < bytes.length; ++i) buffer[i] = bytes.charCodeAt(i);
    return buffer.buffer;
  }

  var stage = document.getElementById('stage');
  var renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(0xf4f4f2, 1);
  stage.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(35, window.innerWidth / window.innerHeight, 0.005, 50);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 0.75));
  var lamp = new THREE.DirectionalLight(0xffffff, 0.65);
  lamp.position.set(0.3, 0.6, 1);
  camera.add(lamp);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.addEventListener('change', function () { draw(); });

  var model = null;      // the loaded glTF scene
  var world = null;      // its world node (z up turned to y up)
  var grasps = [];       // {rank, node, data, closed, open, contacts}
  var current = 0;       // index into grasps
  var centre = new THREE.Vector3(), radius = 0.1, objectNode = null;
  var sheetMode = settings.sheet === '1';

  function sanitized(name) { return THREE.PropertyBinding.sanitizeNodeName(name); }

  function toThree(v) { return new THREE.Vector3(v[0], v[1], v[2]).applyMatrix4(world.matrixWorld); }
  function directionToThree(v) { return new THREE.Vector3(v[0], v[1], v[2]).transformDirection(world.matrixWorld); }

  // Places the camera for a fixed view of grasp i (its hand and the object fill the picture).
  function placeCamera(view, i) {
    var up = directionToThree([0, 0, 1]);
    var d;
    if (view === 'top') d = directionToThree([0.0001, -0.02, 1]);
    else if (view === 'front') d = directionToThree([0, -1, 0.3]);
    else if (view === 'approach' && grasps.length) {
      // Along the approach, from behind the palm and 30 degrees to its side, so that the fingers
      // and the object show past the palm.
      var a = directionToThree(grasps[i].data.approach_direction).normalize();
      var side = up.clone().addScaledVector(a, -up.dot(a));
      if (side.lengthSq() < 1e-6) side = directionToThree([1, 0, 0]).addScaledVector(a, -directionToThree([1, 0, 0]).dot(a));
      d = a.clone().negate().multiplyScalar(Math.cos(Math.PI / 6)).addScaledVector(side.normalize(), Math.sin(Math.PI / 6));
    }
    else d = directionToThree([0.9, -1.1, 0.8]);
    d.normalize();
    camera.up.copy(up);
    if (view === 'approach' && Math.abs(d.dot(up)) > 0.95) camera.up.copy(directionToThree([0, 1, 0]));
    // Frame the object and the shown hand: their bounding sphere fills the view.
    var box = new THREE.Box3();
    if (objectNode) box.expandByObject(objectNode);
    if (grasps.length && grasps[i].closed && hidden.indexOf('hand') < 0) box.expandByObject(grasps[i].closed);
    var sphere = new THREE.Sphere(centre.clone(), radius);
    if (!box.isEmpty()) box.getBoundingSphere(sphere);
    var fov = THREE.MathUtils ? THREE.MathUtils.degToRad(camera.fov) : THREE.Math.degToRad(camera.fov);
    var fit = Math.min(fov, 2 * Math.atan(Math.tan(fov / 2) * camera.aspect));
    camera.position.copy(sphere.center).addScaledVector(d, 1.08 * sphere.radius / Math.sin(fit / 2));
    controls.target.copy(sphere.center);
    camera.lookAt(sphere.center);
  }

  function setView(view) {
    placeCamera(view, current);
    controls.update();
    draw();
  }

  function applyVisibility() {
    var show = function (name) { return hidden.indexOf(name) < 0; };
    var clutter = model.getObjectByName('clutter');
    if (clutter) clutter.visible = document.getElementById('show-clutter').checked && show('clutter');
    var all = document.getElementById('show-all').checked;
    grasps.forEach(function (g, i) {
      var on = all || i === current;
      g.node.visible = on;
      if (g.closed) g.closed.visible = show('hand');
      if (g.open) g.open.visible = show('hand') && show('open') && document.getElementById('show-open').checked && !all;
      if (g.contacts) g.contacts.visible = show('contacts') && document.getElementById('show-contacts').checked;
    });
    document.getElementById('panel').classList.toggle('hidden', !show('panel'));
    var layer = document.getElementById('samples').value;
    ['concm', 'cylcm'].forEach(function (m) {
      var node = model.getObjectByName(sanitized('samples/' + m));
      if (node) node.visible = layer === m;
    });
    // Coloured samples read better on a grey object.
    if (objectNode) objectNode.traverse(function (o) {
      if (!o.isMesh) return;
      if (!o.userData.colour) o.userData.colour = o.material.color.clone();
      o.material.color.copy(layer === 'none' ? o.userData.colour : new THREE.Color(0xb8b8b8));
    });
    var legend = { none: '', concm: 'red: unsafe (ConCM < β); yellow → green: safe', cylcm: 'dark → yellow: CylCM 0 → cap' };
    document.getElementById('samples-legend').textContent = legend[layer] || '';
  }

  function fmt(x, digits) { return typeof x === 'number' ? x.toFixed(digits) : '–'; }

  function caption() {
    if (!grasps.length || sheetMode) return '';
    var d = grasps[current].data;
    return 'rank ' + d.rank + ' · ' + d.reason + ' · ε ' + fmt(d.epsilon, 4) + ' · ' + d.contacts + ' contacts' +
           (typeof d.cost === 'number' ? ' · cost ' + d.cost.toPrecision(4) : '');
  }

  function select(i) {
    if (!grasps.length) return;
    current = (i + grasps.length) % grasps.length;
    var rows = document.querySelectorAll('#grasps tbody tr');
    for (var k = 0; k < rows.length; ++k) rows[k].classList.toggle('current', k === current);
    applyVisibility();
    document.getElementById('caption').textContent = caption();
    if ((settings.view || '') === 'approach') setView('approach');
    draw();
  }

  function fillTable() {
    var body = document.querySelector('#grasps tbody');
    grasps.forEach(function (g, i) {
      var d = g.data;
      var row = document.createElement('tr');
      [String(d.rank), typeof d.cost === 'number' ? d.cost.toPrecision(4) : '–', d.reason, fmt(d.epsilon, 4), String(d.contacts)]
        .forEach(function (text, column) {
          var cell = document.createElement('td');
          cell.textContent = text;
          if (column === 2) cell.className = d.valid ? 'ok' : 'bad';
          if (column === 2 && d.detail) cell.title = d.detail;
          row.appendChild(cell);
        });
      row.addEventListener('click', function () { select(i); });
      body.appendChild(row);
    });
  }

  // The contact sheet: the first 16 grasps in a grid, each hand coloured by its outcome.
  var sheetMaterials = {};
  function sheetMaterial(reason) {
    if (!sheetMaterials[reason])
      sheetMaterials[reason] = new THREE.MeshStandardMaterial({ color: OUTCOME_COLOURS[reason] || 0x555555, metalness: 0, roughness: 0.8, side: THREE.DoubleSide, flatShading: true });
    return sheetMaterials[reason];
  }
  var sheetCells = [];
  function layoutSheet() {
    var sheet = document.getElementById('sheet');
    sheet.innerHTML = '';
    sheetCells = grasps.slice(0, 16);
    var n = sheetCells.length, cols = Math.ceil(Math.sqrt(n)), rows = Math.ceil(n / cols);
    sheet.style.gridTemplateColumns = 'repeat(' + cols + ', 1fr)';
    sheet.style.gridTemplateRows = 'repeat(' + rows + ', 1fr)';
    sheetCells.forEach(function (g) {
      var cell = document.createElement('div');
      var label = document.createElement('span');
      cell.appendChild(label);
      label.textContent = 'rank ' + g.data.rank + ' · ' + g.data.reason + ' · ε ' + fmt(g.data.epsilon, 3);
      label.style.color = '#' + ('00000' + (OUTCOME_COLOURS[g.data.reason] || 0x555555).toString(16)).slice(-6);
      sheet.appendChild(cell);
    });
    return { cols: cols, rows: rows };
  }

  function draw() {
    if (!model) return;
    var w = renderer.domElement.width, h = renderer.domElement.height;
    if (!sheetMode) {
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      renderer.render(scene, camera);
      return;
    }
    var grid = layoutSheet.last || (layoutSheet.last = layoutSheet());
    var cw = Math.floor(w / grid.cols), ch = Math.floor(h / grid.rows);
    renderer.setScissorTest(true);
    camera.aspect = cw / ch;
    camera.updateProjectionMatrix();
    sheetCells.forEach(function (g, i) {
      var x = (i % grid.cols) * cw, y = h - (Math.floor(i / grid.cols) + 1) * ch;
      grasps.forEach(function (other) { other.node.visible = other === g; });
      if (g.open) g.open.visible = false;
      var restore = [];
      if (g.closed) g.closed.traverse(function (o) { if (o.isMesh) { restore.push([o, o.material]); o.material = sheetMaterial(g.data.reason); } });
      placeCamera(settings.view || 'approach', grasps.indexOf(g));
      renderer.setViewport(x, y, cw, ch);
      renderer.setScissor(x, y, cw, ch);
      renderer.render(scene, camera);
      restore.forEach(function (r) { r[0].material = r[1]; });
    });
    placeCamera(settings.view || 'iso', current);
    applyVisibility();
  }

  function pixels() {
    draw();
    var gl = renderer.getContext();
    var w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var out = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  }

  function differing(a, b, mask) {
    var n = 0;
    for (var i = 0; i < a.length; i += 4) {
      if (mask && !mask[i / 4]) continue;
      if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 24) ++n;
    }
    return n;
  }

  // Checks, from the page itself, what the browser test asserts: every node loaded, the hand is
  // drawn where it projects, and switching grasps changes the picture.
  function selftest(expected) {
    var checks = [];
    var nodes = 0, triangles = 0, contacts = 0, graspNodes = 0;
    model.traverse(function (o) {
      if (o === model) return;
      ++nodes;
      if (o.isMesh && o.geometry.index && !o.isLineSegments) triangles += o.geometry.index.count / 3;
      if (o.userData && o.userData.normal) ++contacts;
      if (o.userData && typeof o.userData.rank === 'number') ++graspNodes;
    });
    checks.push({ name: 'nodes', ok: nodes === expected.nodes, detail: nodes + ' of ' + expected.nodes });
    checks.push({ name: 'triangles', ok: triangles === expected.triangles, detail: triangles + ' of ' + expected.triangles });
    checks.push({ name: 'grasps', ok: graspNodes === expected.grasps && grasps.length === expected.grasps, detail: graspNodes + ' of ' + expected.grasps });
    checks.push({ name: 'contacts', ok: contacts === expected.contacts, detail: contacts + ' of ' + expected.contacts });

    sheetMode = false;
    document.getElementById('show-all').checked = false;
    select(0);
    setView('iso');
    var g = grasps[0];
    var withHand = pixels();
    var handParts = [g.closed, g.open].filter(Boolean);
    handParts.forEach(function (p) { p.visible = false; });
    var withoutHand = pixels();
    // Where the hand projects: the hand alone, white on black.
    var saved = { background: renderer.getClearColor().getHex(), visible: [] };
    model.traverse(function (o) { saved.visible.push([o, o.visible]); });
    model.traverse(function (o) { if (o.isMesh || o.isLineSegments || o.isPoints) o.visible = false; });
    var white = new THREE.MeshBasicMaterial({ color: 0xffffff, side: THREE.DoubleSide });
    var swapped = [];
    handParts.forEach(function (p) {
      p.visible = true;
      p.traverse(function (o) { if (o.isMesh) { o.visible = true; swapped.push([o, o.material]); o.material = white; } });
    });
    renderer.setClearColor(0x000000, 1);
    var maskPixels = pixels();
    renderer.setClearColor(saved.background, 1);
    swapped.forEach(function (s) { s[0].material = s[1]; });
    saved.visible.forEach(function (s) { s[0].visible = s[1]; });
    var mask = new Uint8Array(maskPixels.length / 4), inMask = 0;
    for (var i = 0; i < mask.length; ++i) { mask[i] = maskPixels[4 * i] > 128 ? 1 : 0; inMask += mask[i]; }
    var inside = differing(withHand, withoutHand, mask);
    var outside = differing(withHand, withoutHand, mask.map(function (m) { return 1 - m; }));
    checks.push({ name: 'hand drawn', ok: inMask >= 200 && inside >= 0.3 * inMask && outside <= 0.01 * mask.length,
                  detail: inMask + ' pixels where the hand projects, ' + inside + ' of them change when it is hidden; ' + outside + ' change elsewhere' });
    applyVisibility();
    if (expected.samples) {
      var layers = [];
      model.traverse(function (o) { if (o.isPoints) layers.push(o.geometry.attributes.position.count); });
      checks.push({ name: 'samples', ok: layers.length === 2 && layers.every(function (n) { return n === expected.samples; }),
                    detail: layers.length + ' sample layers of ' + layers.join(', ') + ' points, ' + expected.samples + ' expected' });
      var chooser = document.getElementById('samples'), before = chooser.value;
      chooser.value = 'none'; applyVisibility();
      var without = pixels();
      chooser.value = 'concm'; applyVisibility();
      var drawn = differing(without, pixels(), null);
      chooser.value = before; applyVisibility();
      checks.push({ name: 'samples drawn', ok: drawn >= 100, detail: drawn + ' pixels change when the ConCM samples are shown' });
    }
    if (grasps.length >= 2) {
      // A GA's grasps can be near-copies of each other: switch to the one whose approach differs
      // most from the first, so that the picture must change.
      var other = 1, farthest = -1;
      grasps.forEach(function (h, i) {
        if (i === 0) return;
        var a = g.data.approach_position || [0, 0, 0], b = h.data.approach_position || [0, 0, 0];
        var u = g.data.approach_direction || [0, 0, 1], v = h.data.approach_direction || [0, 0, 1];
        var d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) + radius * Math.hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]);
        if (d > farthest) { farthest = d; other = i; }
      });
      var first = pixels();
      select(other);
      var second = pixels();
      var changed = differing(first, second, null);
      checks.push({ name: 'switching grasps', ok: changed >= 200, detail: changed + ' pixels change from rank ' + grasps[0].data.rank + ' to rank ' + grasps[other].data.rank });
      select(0);
    } else {
      checks.push({ name: 'switching grasps', ok: true, skipped: true, detail: 'one grasp only' });
    }
    var result = { ok: checks.every(function (c) { return c.ok; }), width: renderer.domElement.width, height: renderer.domElement.height, checks: checks };
    document.getElementById('selftest').textContent = JSON.stringify(result);
    console.log('graspsynth-viewer selftest: ' + JSON.stringify(result));
  }

  function loaded(gltf) {
    model = gltf.scene;
    scene.add(model);
    model.updateMatrixWorld(true);
    world = model.getObjectByName('world');
    model.traverse(function (o) { if (o.userData && o.userData.role === 'object') objectNode = o; });
    var info = world.userData || {};
    centre = toThree(info.object_centroid || [0, 0, 0]);
    radius = Math.max(info.object_radius || 0.1, 0.03);
    var holder = model.getObjectByName('grasps');
    (holder ? holder.children : []).forEach(function (node) {
      var id = 'grasp-' + node.userData.rank;
      grasps.push({ rank: node.userData.rank, node: node, data: node.userData,
                    closed: node.getObjectByName(sanitized(id + '/closed')), open: node.getObjectByName(sanitized(id + '/open')),
                    contacts: node.getObjectByName(sanitized(id + '/contacts')) });
    });
    var nodes = 0, triangles = 0;
    model.traverse(function (o) {
      if (o === model) return;
      ++nodes;
      if (o.isMesh && o.geometry.index) triangles += o.geometry.index.count / 3;
    });
    fillTable();
    document.getElementById('show-all').checked = settings.all === '1';
    if (model.getObjectByName('samples')) {
      document.getElementById('samples-row').classList.remove('hidden');
      model.traverse(function (o) { if (o.isPoints) { o.material.size = 5; o.material.sizeAttenuation = false; } });
      if (settings.samples === 'concm' || settings.samples === 'cylcm') document.getElementById('samples').value = settings.samples;
    }
    var start = 0;
    if (settings.grasp) grasps.forEach(function (g, i) { if (String(g.rank) === settings.grasp) start = i; });
    if (sheetMode) document.getElementById('sheet').classList.remove('hidden');
    select(start);
    setView(settings.view || 'iso');
    status('loaded ' + nodes + ' nodes, ' + triangles + ' triangles, ' + grasps.length + ' grasps' +
           (grasps.length ? ', showing rank ' + grasps[current].data.rank : ''));
    if (settings.selftest === '1') selftest(JSON.parse(document.getElementById('counts').textContent));
  }

  ['show-clutter', 'show-contacts', 'show-open', 'show-all', 'samples'].forEach(function (id) {
    document.getElementById(id).addEventListener('change', function () { applyVisibility(); draw(); });
  });
  Array.prototype.forEach.call(document.querySelectorAll('button[data-view]'), function (b) {
    b.addEventListener('click', function () { settings.view = b.dataset.view; setView(b.dataset.view); });
  });
  document.getElementById('sheet-button').addEventListener('click', function () {
    sheetMode = !sheetMode;
    document.getElementById('sheet').classList.toggle('hidden', !sheetMode);
    document.getElementById('caption').textContent = caption();
    draw();
  });
  window.addEventListener('keydown', function (e) {
    var toggle = { c: 'show-clutter', k: 'show-contacts', o: 'show-open', a: 'show-all' }[e.key];
    if (toggle) { var box = document.getElementById(toggle); box.checked = !box.checked; applyVisibility(); draw(); }
    else if (e.key === 'n') select(current + 1);
    else if (e.key === 'p') select(current - 1);
    else if (e.key === 's') document.getElementById('sheet-button').click();
    else if (e.key === 'm' && model && model.getObjectByName('samples')) {
      var select = document.getElementById('samples');
      select.selectedIndex = (select.selectedIndex + 1) % select.options.length;
      applyVisibility(); draw();
    }
  });
  window.addEventListener('resize', function () {
    renderer.setSize(window.innerWidth, window.innerHeight);
    layoutSheet.last = null;
    draw();
  });

  try {
    new THREE.GLTFLoader().parse(decodeModel(), '', loaded, function (error) { status('could not load the model: ' + error); });
  } catch (error) {
    status('could not load the model: ' + error);
  }
})();
