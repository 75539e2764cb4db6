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

  const RENDERER_NAMES = { gpu: 'GPU (WebGL2)', cpu: 'CPU reference' };

  function showError(message) {
    $('error').textContent = message;
    $('error').hidden = message === '';
  }

  // A Lab call that returns "" or an error's message: shown, and false when it failed.
  function attempt(message) {
    showError(message);
    return message === '';
  }

  function draw() {
    const ms = lab.render();
    if (ms < 0) {
      showError(`the picture could not be drawn (${lab.renderError()}); the last one stays`);
      return;
    }
    const w = lab.width(), h = lab.height();
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    context.putImageData(new ImageData(new Uint8ClampedArray(lab.pixels()), w, h), 0, 0);
    window.llumFrameMs = ms;
    const by = RENDERER_NAMES[lab.lastRenderer()];
    $('status').textContent = `${w}x${h}, ${lab.shading()}: drawn in ${ms.toFixed(1)} ms by the ${by}`;
    const note = [rendererNote, lab.renderNote()].filter((n) => n !== '').join('; ');
    $('note').textContent = note;
    $('note').hidden = note === '';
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

  const hex = (r, g, b) => '#' + [r, g, b].map((c) =>
    Math.round(Math.min(1, Math.max(0, c)) * 255).toString(16).padStart(2, '0')).join('');
  const rgb = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);

  // The controls show the scene's values.
  function showScene() {
    for (const r of document.querySelectorAll('input[name=shading]')) r.checked = r.value === lab.shading();
    for (const r of document.querySelectorAll('input[name=normals]')) r.checked = r.value === lab.normals();
    $('size').value = `${lab.width() || ''}x${lab.height() || ''}`;
    const light = vector(lab.lightPosition(0));
    $('light').disabled = light.length === 0;
    ['lx', 'ly', 'lz'].forEach((id, i) => {
      $(id).value = light.length ? light[i] : 0;
      $(id).nextElementSibling.value = $(id).value;
    });
    const m = vector(lab.material());
    $('material').disabled = m.length === 0;
    if (m.length) {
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

  function setMaterial() {
    const v = new module.FloatVector();
    [...rgb($('ka').value), ...rgb($('kd').value), ...rgb($('ks').value), Number($('n').value)]
      .forEach((x) => v.push_back(x));
    lab.setMaterial(v);
    v.delete();
    $('n').nextElementSibling.value = $('n').value;
    draw();
  }

  function setSize(text) {
    const m = /^(\d+)x(\d+)$/.exec(text);
    if (!m) return attempt(`size is WIDTHxHEIGHT, e.g. 800x600, not "${text}"`);
    return attempt(lab.setSize(Number(m[1]), Number(m[2])));
  }

  // A scene file or a model, as `llum render NAME` run in the file's folder reads it: the
  // bytes go into the module's file system, in /upload, the current folder there.
  async function load(name, bytes) {
    const FS = module.FS;
    if (!FS.analyzePath('/upload').exists) FS.mkdir('/upload');
    FS.chdir('/upload');
    FS.writeFile(name, bytes);
    const ok = attempt(lab.loadFile(name));
    FS.unlink(name);
    return ok;
  }

  async function openFile(file) {
    changed(await load(file.name, new Uint8Array(await file.arrayBuffer())));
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
    for (const name of module.Lab.sceneNames().split(',')) $('scene').add(new Option(name, name));
    $('scene').addEventListener('change', () => changed(attempt(lab.loadNamed($('scene').value))));
    $('size').addEventListener('change', () => changed(setSize($('size').value)));
    $('renderer').addEventListener('change', () => { chooseRenderer($('renderer').value); draw(); });
    $('file').addEventListener('change', () => { if ($('file').files[0]) openFile($('file').files[0]); });
    canvas.addEventListener('dragover', (e) => e.preventDefault());
    canvas.addEventListener('drop', (e) => {
      e.preventDefault();
      if (e.dataTransfer.files[0]) openFile(e.dataTransfer.files[0]);
    });
    for (const r of document.querySelectorAll('input[name=shading]'))
      r.addEventListener('change', () => changed(attempt(lab.setShading(r.value))));
    for (const r of document.querySelectorAll('input[name=normals]'))
      r.addEventListener('change', () => changed(attempt(lab.setNormals(r.value))));
    for (const id of ['lx', 'ly', 'lz'])
      $(id).addEventListener('input', () => {
        $(id).nextElementSibling.value = $(id).value;
        lab.setLightPosition(0, Number($('lx').value), Number($('ly').value), Number($('lz').value));
        draw();
      });
    for (const id of ['ka', 'kd', 'ks', 'n']) $(id).addEventListener('input', setMaterial);
    canvas.addEventListener('click', (e) => {
      // From the canvas's content box (inside its border) to image pixels, however it is scaled.
      const box = canvas.getBoundingClientRect();
      const x = Math.floor((e.clientX - box.left - canvas.clientLeft) * canvas.width / canvas.clientWidth);
      const y = Math.floor((e.clientY - box.top - canvas.clientTop) * canvas.height / canvas.clientHeight);
      $('explain').textContent = lab.explain(x, y);
    });
  }

  // The PNG of the rendered image alone (not the controls).
  window.llumSnapshot = () => canvas.toDataURL('image/png');
  // For the tests and the curious: the Lab itself and the scene as a scene file.
  window.llumLab = () => lab;
  window.llumSceneJson = () => lab.sceneJson();
  // The renderer of the last frame: "gpu" or "cpu".
  window.llumRenderer = () => lab.lastRenderer();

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
