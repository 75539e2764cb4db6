// The page's glue: HTML controls to llum's Lab (web/src/Lab.h, through embind) and the
// picture to a canvas. No framework; everything that computes is llum's C++.
'use strict';
(function () {
  let resolveReady, rejectReady;
  // Resolved after the first frame is on the canvas (the browser tests wait for it).
  window.llumReady = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });

  const $ = (id) => document.getElementById(id);
  const canvas = $('picture');
  const context = canvas.getContext('2d');
  let module = null;
  let lab = null;
  let rendererNote = ''; // why the renderer asked for is not the one drawing, or ''
  let explained = null; // the pixel last explained, [x, y], whose vectors are drawn
  let keyCursor = null; // the keyboard's pixel, [x, y]
  let lastVectors = []; // what the overlay shows: { name, from: [x, y], to: [x, y] } in image pixels

  // The page's words: llum's one message catalogue (llum/Messages.h, the module's
  // messages(LANG)), in the language chosen with #lang, remembered in localStorage, at first
  // the browser's (navigator.languages: the first of ca, es or en it names; else en).
  const LANGUAGES = ['ca', 'es', 'en'];
  let words = {};
  let language = 'en';
  function say(id, ...args) {
    const text = words[id] ?? id;
    return text.replace(/\{(\d)\}/g, (all, n) => (args[n - 1] === undefined ? all : String(args[n - 1])));
  }
  function browserLanguage() {
    for (const tag of navigator.languages ?? [navigator.language ?? 'en']) {
      const primary = String(tag).toLowerCase().split('-')[0];
      if (LANGUAGES.includes(primary)) return primary;
    }
    return 'en';
  }
  function storedLanguage() {
    try {
      const stored = localStorage.getItem('llum-lang');
      return LANGUAGES.includes(stored) ? stored : null;
    } catch (e) {
      return null; // storage refused (a private window): the browser's language
    }
  }
  // Every element with data-msg="ID" shows that message; the selects' numbered options and
  // the status line are redrawn in the language.
  function applyLanguage(code) {
    language = LANGUAGES.includes(code) ? code : 'en';
    words = JSON.parse(module.messages(language));
    document.documentElement.lang = language;
    for (const element of document.querySelectorAll('[data-msg]')) element.textContent = say(element.dataset.msg);
    $('lang').value = language;
    for (const side of ['left', 'right'])
      for (const option of $(side).options) option.textContent = option.value === 'none' ? say('name.none') : option.value;
    $('light-index').replaceChildren();
    $('object-index').replaceChildren();
  }
  const rendererName = (name) => say(name === 'gpu' ? 'web.by.gpu' : 'web.by.cpu');

  function showError(message) {
    $('error').textContent = message;
    $('error').hidden = message === '';
  }

  // A Lab call that returns "" or an error's message: shown, and false when it failed.
  function attempt(message) {
    showError(message);
    return message === '';
  }

  // The picture as large as its column allows, at a scale in sixteenths that makes its drawn
  // size whole CSS pixels (so that a pointer's position maps to the same image pixel on both
  // axes, and image pixels stay square): the size it is drawn at changes, never the image's.
  function fitPicture() {
    const view = $('view');
    const w = canvas.width, h = canvas.height;
    if (!w || !h) return;
    const below = ['views', 'status', 'note', 'error'].reduce((sum, id) => sum + ($(id).hidden ? 0 : $(id).offsetHeight + 4), 0);
    const room = Math.min((view.clientWidth - 4) / w, (view.clientHeight - below - 8) / h);
    let scale = 0;
    for (let m = Math.floor(room * 16); m >= 1 && !scale; --m)
      if ((w * m) % 16 === 0 && (h * m) % 16 === 0) scale = m / 16;
    if (!scale) scale = room >= 1 ? Math.floor(room) : 1 / Math.ceil(1 / Math.max(room, 1e-3));
    canvas.style.width = `${w * scale}px`;
    canvas.style.height = `${h * scale}px`;
  }

  // Your shaders (editor.js), while ticked and compiled: the picture is theirs, yours beside
  // the reference; otherwise, or when they cannot draw, the lab's.
  const yoursDrawing = () => (window.llumYours && window.llumYours.active() ? window.llumYours : null);

  function draw() {
    const start = performance.now();
    const yours = yoursDrawing();
    const drawn = yours && yours.render() ? yours.source() : lab;
    const ok = drawn !== lab || lab.render() >= 0;
    if (!ok) {
      showError(`the picture could not be drawn (${lab.renderError()}); the last one stays`);
      return;
    }
    const w = drawn.width(), h = drawn.height();
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    context.putImageData(new ImageData(new Uint8ClampedArray(drawn.pixels()), w, h), 0, 0);
    // The real time: the draw, the read back and the copy onto the canvas, as the page waits
    // for them (performance.now, whose resolution the browser may coarsen to 0.1 ms).
    const ms = performance.now() - start;
    window.llumFrameMs = ms;
    const by = rendererName(lab.lastRenderer());
    const took = ms >= 10 ? ms.toFixed(0) : ms >= 0.1 ? ms.toFixed(1) : '< 0.1';
    const c = controls();
    const shading = c.shading === 'none' ? say('name.none') : c.shading;
    $('status').removeAttribute('data-msg'); // "loading..." no more
    $('status').textContent = say('web.drawn', `${c.width}x${c.height}`,
      c.split ? say('web.each-view') : '', shading, took, by);
    const note = [rendererNote, lab.renderNote()].filter((n) => n !== '').join('; ');
    $('note').textContent = note;
    $('note').hidden = note === '';
    const heat = lab.heatMapMax();
    $('views').textContent = c.split
      ? lab.viewLabels(language) + (heat >= 0 ? `\n${say('lab.heat-max', heat)}` : '') : '';
    if (drawn !== lab) {
      explained = null; // the vectors are the lab's scene's
      $('status').textContent = yours.status(ms);
      $('views').textContent = yours.views();
    }
    fitPicture();
    drawVectors();
  }

  // The explain vectors of the explained pixel, as the viewer draws them (apps/viewer/
  // Vectors.cpp's colours and names), projected by Lab::vectors with the scene's camera: 2D
  // lines on the overlay canvas, at the picture's displayed size.
  const VECTOR_COLOURS = ['rgb(255,255,255)', 'rgb(60,220,255)', 'rgb(255,220,40)', 'rgb(255,60,220)'];
  function drawVectors() {
    const overlay = $('vectors');
    const w = canvas.clientWidth, h = canvas.clientHeight;
    overlay.style.left = `${canvas.offsetLeft + canvas.clientLeft}px`;
    overlay.style.top = `${canvas.offsetTop + canvas.clientTop}px`;
    overlay.style.width = `${w}px`;
    overlay.style.height = `${h}px`;
    if (overlay.width !== w || overlay.height !== h) { overlay.width = w; overlay.height = h; }
    const g = overlay.getContext('2d');
    g.clearRect(0, 0, w, h);
    lastVectors = [];
    const sx = w / canvas.width, sy = h / canvas.height;
    drawKeyCursor(g, sx, sy);
    if (!explained) return;
    const v = vector(lab.vectors(explained[0], explained[1]));
    const blinn = controls().specular === 'blinn';
    g.lineWidth = 2;
    g.font = '12px sans-serif';
    for (let i = 0; i + 5 < v.length; i += 6) {
      const kind = v[i], light = v[i + 1];
      const name = ['N', 'v', `L${light}`, `${blinn ? 'H' : 'R'}${light}`][kind];
      const from = [v[i + 2], v[i + 3]], to = [v[i + 4], v[i + 5]];
      lastVectors.push({ name, from, to });
      const a = [from[0] * sx, from[1] * sy], b = [to[0] * sx, to[1] * sy];
      g.strokeStyle = g.fillStyle = VECTOR_COLOURS[kind];
      g.beginPath();
      g.moveTo(a[0], a[1]);
      g.lineTo(b[0], b[1]);
      g.stroke();
      const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
      if (len > 1) { // the arrow's head
        const u = [(b[0] - a[0]) / len, (b[1] - a[1]) / len], n = [-u[1], u[0]];
        const c = [b[0] - 8 * u[0], b[1] - 8 * u[1]];
        g.beginPath();
        g.moveTo(b[0], b[1]);
        g.lineTo(c[0] + 4 * n[0], c[1] + 4 * n[1]);
        g.lineTo(c[0] - 4 * n[0], c[1] - 4 * n[1]);
        g.fill();
      }
      g.fillText(name, b[0] + 3, b[1] + 4);
    }
    if (explained) { // the marker on the picked pixel
      g.strokeStyle = 'rgb(255,255,255)';
      g.lineWidth = 1;
      g.strokeRect((explained[0] + 0.5) * sx - 3, (explained[1] + 0.5) * sy - 3, 6, 6);
    }
  }

  // The keyboard's cursor, while the picture has the focus: a dashed box round its pixel.
  function drawKeyCursor(g, sx, sy) {
    if (!keyCursor || document.activeElement !== canvas) return;
    g.save();
    g.setLineDash([3, 2]);
    g.strokeStyle = 'rgb(0,255,0)';
    g.lineWidth = 1;
    g.strokeRect(keyCursor[0] * sx - 2, keyCursor[1] * sy - 2, sx + 4, sy + 4);
    g.restore();
  }

  // "gpu" (llum's GlRenderer on WebGL2) or "cpu" (the reference). Without WebGL2 the page
  // stays on the CPU and says so.
  function chooseRenderer(name) {
    const message = lab.setRenderer(name);
    if (name === 'gpu' && message !== '') {
      rendererNote = message;
      $('renderer').querySelector('option[value=gpu]').disabled = true;
    } else if (message === '') {
      rendererNote = '';
    }
    $('renderer').value = lab.renderer();
    return name === 'gpu' || message === '' ? '' : message;
  }

  function vector(v) {
    const out = [];
    for (let i = 0; i < v.size(); ++i) out.push(v.get(i));
    v.delete();
    return out;
  }

  // What the controls show of the lab (lab::controlsJson), and a number for a command line:
  // the float the module holds, written so that it reads back as that float.
  const controls = () => JSON.parse(lab.controls());
  const num = (x) => String(Math.fround(x));

  const hex = (r, g, b) => '#' + [r, g, b].map((c) =>
    Math.round(Math.min(1, Math.max(0, c)) * 255).toString(16).padStart(2, '0')).join('');
  const rgb = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);

  // The light and the object the controls below act on (the first of each at first).
  let lightIndex = 0, objectIndex = 0;
  function fillIndex(select, count, name, index) {
    if (select.options.length !== count) {
      select.replaceChildren(...Array.from({ length: count }, (_, i) => new Option(`${name} ${i}`, i)));
    }
    const i = Math.min(index, Math.max(0, count - 1));
    select.value = String(i);
    select.disabled = count < 2;
    return i;
  }

  // The controls show the scene's values.
  function showScene() {
    const c = controls();
    lightIndex = fillIndex($('light-index'), c.lights.length, say('lab.light-word'), lightIndex);
    objectIndex = fillIndex($('object-index'), c.materials.length, say('lab.object'), objectIndex);
    for (const r of document.querySelectorAll('input[name=shading]')) r.checked = r.value === c.shading;
    for (const r of document.querySelectorAll('input[name=normals]')) r.checked = r.value === c.normals;
    for (const r of document.querySelectorAll('input[name=specular]')) r.checked = r.value === c.specular;
    $('weighting').value = c.weighting || 'uniform';
    $('weighting').disabled = c.normals !== 'vertex';
    $('subdivisions').disabled = c.subdivisions < 0;
    $('subdivisions').value = c.subdivisions < 0 ? '' : c.subdivisions;
    $('size').value = `${c.width || ''}x${c.height || ''}`; // one view's
    const light = c.lights[lightIndex];
    $('light').disabled = !light;
    ['lx', 'ly', 'lz'].forEach((id, i) => {
      $(id).value = light ? light.position[i] : 0;
      $(id).nextElementSibling.value = light ? light.position[i].toFixed(2) : '';
    });
    if (light) $('lc').value = hex(...light.color);
    for (const r of document.querySelectorAll('input[name=space]')) r.checked = light !== undefined && r.value === light.space;
    const m = c.materials[objectIndex];
    $('material').disabled = !m;
    if (m) {
      $('ka').value = hex(m[0], m[1], m[2]);
      $('kd').value = hex(m[3], m[4], m[5]);
      $('ks').value = hex(m[6], m[7], m[8]);
      $('n').value = m[9];
      $('n').nextElementSibling.value = m[9];
    }
  }

  function changed(ok) {
    if (!ok) return;
    draw();
    showScene();
  }

  // The object's whole material, as the viewer's script lines set it.
  function setMaterial() {
    lab.run([`select ${objectIndex}`, ...['ka', 'kd', 'ks'].map((k) => `material ${k} ${rgb($(k).value).map(num).join(' ')}`),
      `material n ${num(Number($('n').value))}`].join('\n'));
    $('n').nextElementSibling.value = $('n').value;
    draw();
  }

  function setSize(text) {
    const m = /^(\d+)x(\d+)$/.exec(text);
    if (!m) return attempt(`size is WIDTHxHEIGHT, e.g. 800x600, not "${text}"`);
    return attempt(lab.setSize(Number(m[1]), Number(m[2])));
  }

  // A scene file or a model, as `llum render NAME` run in the file's folder reads it: the
  // bytes go into the module's file system, a folder of /upload of their own, the current
  // folder there. The scene's folder stays while it is shown: a model is read again when its
  // normals, weighting or subdivisions change. A file that fails goes at once.
  let sceneFolder = null;
  let uploads = 0;
  function removeFolder(folder) {
    const FS = module.FS;
    for (const entry of FS.readdir(folder)) if (entry !== '.' && entry !== '..') FS.unlink(`${folder}/${entry}`);
    FS.rmdir(folder);
  }
  async function load(name, bytes) {
    const FS = module.FS;
    if (!FS.analyzePath('/upload').exists) FS.mkdir('/upload');
    const folder = `/upload/${++uploads}`;
    FS.mkdir(folder);
    FS.chdir(folder);
    FS.writeFile(name, bytes);
    const ok = attempt(lab.loadFile(name));
    const gone = ok ? sceneFolder : folder;
    if (ok) sceneFolder = folder;
    FS.chdir(sceneFolder ?? '/');
    if (gone) removeFolder(gone);
    return ok;
  }

  // A file that cannot be read (gone from the disk since it was chosen, a revoked blob) is one
  // message; the last scene stays.
  async function openFile(file) {
    let bytes;
    try {
      bytes = new Uint8Array(await file.arrayBuffer());
    } catch (e) {
      attempt(`${file.name}: the file could not be read (${e.message || e.name}); the last scene stays`);
      return;
    }
    explained = null;
    changed(await load(file.name, bytes));
  }

  // Image pixels (fractions) under a pointer event, however the canvas is scaled.
  function pixelAt(e) {
    const box = canvas.getBoundingClientRect();
    return [(e.clientX - box.left - canvas.clientLeft) * canvas.width / canvas.clientWidth,
      (e.clientY - box.top - canvas.clientTop) * canvas.height / canvas.clientHeight];
  }

  // Shift-drag, or any drag with "a drag moves the light" checked, moves the chosen light in the plane
  // through it parallel to the screen (Lab::dragLight); a click without a move explains.
  function wireDrag() {
    let last = null, moved = false;
    canvas.addEventListener('pointerdown', (e) => {
      if (e.button !== 0 || !(e.shiftKey || $('drag-light').checked) || controls().lights.length === 0) return;
      last = pixelAt(e);
      moved = false;
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!last) return;
      const at = pixelAt(e);
      if (!attempt(lab.dragLight(lightIndex, last[0], last[1], at[0], at[1]))) { last = null; return; }
      last = at;
      moved = true;
      draw();
      showScene();
    });
    const end = () => { last = null; };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    // The click that ends a drag explains nothing.
    canvas.addEventListener('click', (e) => { if (moved) { moved = false; e.stopImmediatePropagation(); } }, true);
    $('drag-light').addEventListener('change', () => canvas.classList.toggle('drag-light', $('drag-light').checked));
  }

  function setSplit() {
    changed(attempt(lab.run(`split ${$('left').value} ${$('right').value}\n${$('split').checked ? '' : 'split off\n'}` +
      `heatmap ${$('heat').checked ? 'on' : 'off'}`)));
  }

  // ?scene=URL: a scene file from the same site or another (no folders, so no mesh files).
  async function fetchScene(url) {
    try {
      const response = await fetch(url);
      if (!response.ok) return attempt(`${url}: ${response.status} ${response.statusText}`);
      const name = new URL(url, location.href).pathname.split('/').pop() || 'scene.json';
      return load(name, new Uint8Array(await response.arrayBuffer()));
    } catch (e) {
      return attempt(`${url}: ${e.message}`);
    }
  }

  function wire() {
    // The lecture's figures' scenes (lecture/NAME) in a group of their own.
    const figures = document.createElement('optgroup');
    figures.label = "the lecture's figures";
    for (const name of module.Lab.sceneNames().split(',')) {
      const option = new Option(name.replace(/^lecture\//, ''), name);
      (name.startsWith('lecture/') ? figures : $('scene')).appendChild(option);
    }
    if (figures.children.length) $('scene').appendChild(figures);
    $('scene').addEventListener('change', () => {
      explained = null;
      changed(attempt(lab.loadNamed($('scene').value)));
    });
    $('size').addEventListener('change', () => changed(setSize($('size').value)));
    $('renderer').addEventListener('change', () => { chooseRenderer($('renderer').value); draw(); });
    $('file').addEventListener('change', () => { if ($('file').files[0]) openFile($('file').files[0]); });
    canvas.addEventListener('dragover', (e) => e.preventDefault());
    canvas.addEventListener('drop', (e) => {
      e.preventDefault();
      if (e.dataTransfer.files[0]) openFile(e.dataTransfer.files[0]);
    });
    for (const r of document.querySelectorAll('input[name=shading]'))
      r.addEventListener('change', () => changed(attempt(lab.run(`shading ${r.value}`))));
    for (const r of document.querySelectorAll('input[name=normals]'))
      r.addEventListener('change', () => changed(attempt(lab.setNormals(r.value))));
    for (const r of document.querySelectorAll('input[name=specular]'))
      r.addEventListener('change', () => changed(attempt(lab.run(`specular ${r.value}`))));
    for (const r of document.querySelectorAll('input[name=space]'))
      r.addEventListener('change', () => changed(attempt(lab.run(`light ${lightIndex} space ${r.value}`))));
    $('weighting').addEventListener('change', () => changed(attempt(lab.setWeighting($('weighting').value))));
    $('subdivisions').addEventListener('change', () =>
      changed(attempt(lab.setSubdivisions(Math.round(Number($('subdivisions').value))))));
    $('lc').addEventListener('input', () =>
      changed(attempt(lab.run(`light ${lightIndex} color ${rgb($('lc').value).map(num).join(' ')}`))));
    for (const mode of ['none', 'flat', 'gouraud', 'phong'])
      for (const side of ['left', 'right']) $(side).add(new Option(mode, mode));
    $('left').value = 'gouraud';
    $('right').value = 'phong';
    for (const id of ['split', 'left', 'right', 'heat']) $(id).addEventListener('change', setSplit);
    wireDrag();
    // A lost WebGL2 context (the GPU reset, too many contexts, WEBGL_lose_context): the CPU
    // reference draws from then on, and says so.
    $('gl-canvas').addEventListener('webglcontextlost', (e) => {
      e.preventDefault(); // so that the browser may restore it
      lab.loseGpu();
      rendererNote = 'the WebGL2 context was lost: the page draws with the CPU reference';
      $('renderer').querySelector('option[value=gpu]').disabled = true;
      $('renderer').value = lab.renderer();
      draw();
    });
    $('gl-canvas').addEventListener('webglcontextrestored', () => {
      $('renderer').querySelector('option[value=gpu]').disabled = false;
      rendererNote = 'the WebGL2 context is back: choose the GPU renderer to draw with it again';
      draw();
    });
    for (const id of ['lx', 'ly', 'lz'])
      $(id).addEventListener('input', () => {
        $(id).nextElementSibling.value = $(id).value;
        lab.setLightPosition(lightIndex, Number($('lx').value), Number($('ly').value), Number($('lz').value));
        draw();
      });
    for (const id of ['ka', 'kd', 'ks', 'n']) $(id).addEventListener('input', setMaterial);
    $('light-index').addEventListener('change', () => { lightIndex = Number($('light-index').value); showScene(); });
    $('object-index').addEventListener('change', () => { objectIndex = Number($('object-index').value); showScene(); });
    canvas.addEventListener('click', (e) => {
      // From the canvas's content box (inside its border) to image pixels, however it is scaled.
      const box = canvas.getBoundingClientRect();
      const x = Math.floor((e.clientX - box.left - canvas.clientLeft) * canvas.width / canvas.clientWidth);
      const y = Math.floor((e.clientY - box.top - canvas.clientTop) * canvas.height / canvas.clientHeight);
      explainAt(x, y);
    });
    wireKeyboard();
    window.addEventListener('resize', () => { fitPicture(); drawVectors(); });
  }

  function explainAt(x, y) {
    const yours = yoursDrawing();
    $('explain').removeAttribute('data-msg'); // an explanation, no more the hint
    $('explain').textContent = yours ? yours.explain(x, y) : lab.explain(x, y);
    explained = yours ? null : [x, y];
    drawVectors();
  }

  // The picture from the keyboard (it takes the focus, tabindex 0): the arrows move a cursor
  // pixel (with Ctrl or Alt by 10), Enter or Space explains it, Shift with an arrow moves light
  // 1 by 10 pixels on the screen as a drag would.
  function wireKeyboard() {
    const ARROWS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    canvas.addEventListener('keydown', (e) => {
      const d = ARROWS[e.key];
      if (!keyCursor) keyCursor = [Math.floor(canvas.width / 2), Math.floor(canvas.height / 2)];
      if (d && e.shiftKey) {
        const [x, y] = [keyCursor[0] + 0.5, keyCursor[1] + 0.5];
        if (controls().lights.length > 0 && attempt(lab.dragLight(lightIndex, x, y, x + 10 * d[0], y + 10 * d[1]))) {
          draw();
          showScene();
        }
      } else if (d) {
        const step = e.ctrlKey || e.altKey ? 10 : 1;
        keyCursor = [Math.min(canvas.width - 1, Math.max(0, keyCursor[0] + step * d[0])),
          Math.min(canvas.height - 1, Math.max(0, keyCursor[1] + step * d[1]))];
        drawVectors();
      } else if (e.key === 'Enter' || e.key === ' ') {
        explainAt(keyCursor[0], keyCursor[1]);
      } else {
        return;
      }
      e.preventDefault();
    });
    canvas.addEventListener('focus', drawVectors);
    canvas.addEventListener('blur', drawVectors);
  }

  // The PNG of the rendered image alone (not the controls).
  window.llumSnapshot = () => canvas.toDataURL('image/png');
  // For the tests and the curious: the Lab itself and the scene as a scene file.
  window.llumLab = () => lab;
  window.llumSceneJson = () => lab.sceneJson();
  // The renderer of the last frame: "gpu" or "cpu".
  window.llumRenderer = () => lab.lastRenderer();
  // The explain vectors on the overlay (image pixels): [{ name, from, to }].
  window.llumVectors = () => lastVectors;
  // For editor.js: the module (its StudentPair) and a new frame.
  window.llumModule = () => module;
  window.llumDraw = () => draw();
  // The page's language ("ca", "es" or "en") and a message of it, for editor.js and the tests.
  window.llumLanguage = () => language;
  window.llumSay = (id, ...args) => say(id, ...args);

  // ?renderer=gpu|cpu&scene=NAME&shading=MODE&size=WxH
  async function applyParameters() {
    const p = new URLSearchParams(location.search);
    let ok = attempt(chooseRenderer(p.get('renderer') ?? 'gpu'));
    if (ok && p.has('scene')) {
      const scene = p.get('scene');
      if (module.Lab.sceneNames().split(',').includes(scene)) {
        $('scene').value = scene;
        ok = attempt(lab.loadNamed(scene));
      } else {
        ok = await fetchScene(scene);
      }
    }
    if (ok && p.has('shading')) ok = attempt(lab.setShading(p.get('shading')));
    if (ok && p.has('size')) ok = setSize(p.get('size'));
  }

  createLlum().then(async (m) => {
    module = m;
    lab = new module.Lab();
    wire();
    applyLanguage(storedLanguage() ?? browserLanguage());
    $('lang').addEventListener('change', () => {
      applyLanguage($('lang').value);
      try { localStorage.setItem('llum-lang', language); } catch (e) { /* not remembered */ }
      draw();
      showScene();
    });
    await applyParameters();
    const error = $('error').textContent;
    draw();
    showScene();
    showError(error);
    window.llumFirstFrameMs = performance.now(); // since the page began to load
    resolveReady();
  }).catch((e) => {
    showError(String(e));
    rejectReady(e);
  });
})();
