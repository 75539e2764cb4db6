// Your shaders on the page: two editors (vertex, fragment) with line numbers, kept in the
// browser's storage, a file opened or dropped on either; the pair compiled by WebGL2 through
// llum's translation to GLSL ES 3.00 (web/src/StudentPair.h) and drawn beside the reference
// with the heat map. page.js draws the picture: it asks window.llumYours for it while "your
// shaders" is ticked.
'use strict';
(function () {
  const $ = (id) => document.getElementById(id);
  // As llum check reads a shader file (readShaderFile: src/check/StudentProgram.cpp).
  const MAX_SHADER_BYTES = 1 << 20;
  const STORE = { vertex: 'llum.yours.vertex', fragment: 'llum.yours.fragment', shown: 'llum.yours.shown', reference: 'llum.yours.reference' };

  // The course's interface as a starting point: the attributes and uniforms llum check binds
  // by these names (docs/check.md), and a main to fill in.
  const START = {
    vertex: `#version 330 core

in vec3 vertex;
in vec3 normal;

in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

uniform vec3 posFocus;  // the light's position, in SCA
uniform vec3 If;        // the light's colour
uniform vec3 Ia;        // the ambient light

void main()
{
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
`,
    fragment: `#version 330 core

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 If;
uniform vec3 Ia;

out vec4 FragColor;

void main()
{
    FragColor = vec4(0.0, 0.0, 0.0, 1.0); // your lighting here
}
`,
  };

  const STAGES = ['vertex', 'fragment'];
  let pair = null;
  let lastGood = { vertex: '', fragment: '' };
  let diagnostics = [];
  let drawError = '';
  let compiledOnce = false;

  function say(message) {
    $('yours-message').textContent = message;
    $('yours-message').hidden = message === '';
  }

  function store(key, value) {
    try {
      localStorage.setItem(key, value);
      return true;
    } catch (e) {
      say(`your text is not kept: the browser's storage refused it (${e.name})`);
      return false;
    }
  }

  const bytes = (text) => new Blob([text]).size;

  // The gutter's numbers, those with a diagnostic marked (its text as the title).
  function number(stage) {
    const area = $(`${stage}-text`), gutter = $(`${stage}-lines`);
    const lines = area.value.split('\n').length;
    const marks = new Map();
    for (const d of diagnostics) if (d.stage === stage && d.line > 0)
      marks.set(d.line, (marks.has(d.line) ? marks.get(d.line) + '\n' : '') + d.text);
    const out = [];
    for (let i = 1; i <= lines; ++i) {
      const span = document.createElement('span');
      span.textContent = String(i);
      if (marks.has(i)) { span.className = 'bad'; span.title = marks.get(i); }
      out.push(span, document.createTextNode('\n'));
    }
    gutter.replaceChildren(...out);
    gutter.scrollTop = area.scrollTop;
  }

  // The diagnostics of a stage under its editor, each a button that selects its line.
  function list(stage) {
    const items = diagnostics.filter((d) => d.stage === stage || (stage === 'fragment' && d.stage === ''));
    $(`${stage}-errors`).replaceChildren(...items.map((d) => {
      const li = document.createElement('li');
      li.textContent = d.text;
      if (d.line > 0) {
        li.tabIndex = 0;
        li.addEventListener('click', () => selectLine(stage, d.line));
      }
      return li;
    }));
  }

  function selectLine(stage, line) {
    const area = $(`${stage}-text`);
    const lines = area.value.split('\n');
    const start = lines.slice(0, line - 1).reduce((n, l) => n + l.length + 1, 0);
    area.focus();
    area.setSelectionRange(start, start + (lines[line - 1] ?? '').length);
    const height = area.scrollHeight / Math.max(1, lines.length);
    area.scrollTop = Math.max(0, (line - 3) * height);
  }

  function refresh() {
    for (const s of STAGES) { number(s); list(s); }
  }

  // A text for an editor: refused whole (one message, the editor unchanged) when it is bigger
  // than a shader can be.
  function setText(stage, text) {
    $(`${stage}-text`).value = text;
    lastGood[stage] = text;
    store(STORE[stage], text);
    number(stage);
  }

  // A file opened or dropped on an editor, checked as llum check reads a shader file: the same
  // messages for one too big, binary or empty; a file that is not UTF-8 read as Latin-1.
  async function openFile(stage, file) {
    if (file.size > MAX_SHADER_BYTES) {
      say(`${file.name}: ${file.size} bytes: too big for a shader (at most ${MAX_SHADER_BYTES})`);
      return;
    }
    let data;
    try {
      data = new Uint8Array(await file.arrayBuffer());
    } catch (e) {
      say(`${file.name}: the file could not be read (${e.message || e.name}); the editor is unchanged`);
      return;
    }
    const nul = data.indexOf(0);
    if (nul >= 0) {
      say(`${file.name}: byte ${nul} is 0: a binary file, not a shader`);
      return;
    }
    let text;
    try {
      text = new TextDecoder('utf-8', { fatal: true }).decode(data);
    } catch {
      text = new TextDecoder('latin1').decode(data);
    }
    if (text.trim() === '') {
      say(`${file.name}: empty: no shader in it`);
      return;
    }
    say('');
    setText(stage, text);
  }

  function wireEditor(stage) {
    const area = $(`${stage}-text`);
    area.addEventListener('paste', (e) => {
      const text = e.clipboardData?.getData('text') ?? '';
      const size = bytes(text);
      const after = bytes(area.value) - bytes(area.value.slice(area.selectionStart, area.selectionEnd)) + size;
      if (after > MAX_SHADER_BYTES) {
        e.preventDefault();
        say(`the paste is ${size} bytes: too big for a shader (at most ${MAX_SHADER_BYTES}); the ${stage} shader is unchanged`);
      }
    });
    area.addEventListener('input', () => {
      if (bytes(area.value) > MAX_SHADER_BYTES) { // a drop of text, an input no paste event saw
        area.value = lastGood[stage];
        say(`the ${stage} shader would be over ${MAX_SHADER_BYTES} bytes: too big for a shader; it is unchanged`);
      } else {
        lastGood[stage] = area.value;
        store(STORE[stage], area.value);
      }
      number(stage);
    });
    area.addEventListener('scroll', () => { $(`${stage}-lines`).scrollTop = area.scrollTop; });
    let escaped = false; // Esc, then Tab: the focus moves on, as from any field
    area.addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) { e.preventDefault(); compileAndDraw(); }
      const leave = escaped;
      escaped = e.key === 'Escape';
      if (e.key === 'Tab' && !leave && !e.shiftKey && !e.ctrlKey && !e.altKey) { // Tab indents
        e.preventDefault();
        area.setRangeText('    ', area.selectionStart, area.selectionEnd, 'end');
        area.dispatchEvent(new Event('input'));
      }
    });
    $(`${stage}-file`).addEventListener('change', (e) => { if (e.target.files[0]) openFile(stage, e.target.files[0]); e.target.value = ''; });
    area.addEventListener('dragover', (e) => e.preventDefault());
    area.addEventListener('drop', (e) => {
      if (!e.dataTransfer.files.length) return; // text: the input event checks it
      e.preventDefault();
      openFile(stage, e.dataTransfer.files[0]);
    });
  }

  function compileAndDraw() {
    if (!pair) return;
    const result = JSON.parse(pair.compile($('vertex-text').value, $('fragment-text').value));
    diagnostics = result.diagnostics;
    refresh();
    window.llumYoursCompiled = result;
    $('yours-notes').textContent = result.notes.join('\n');
    if (!result.ok) {
      say(result.message);
    } else {
      say('');
      compiledOnce = true;
    }
    window.llumDraw();
  }

  // The canvas of the pair's context, new after a loss: a lost context's canvas gives only
  // that lost context again.
  function freshCanvas() {
    const old = $('student-canvas');
    const canvas = document.createElement('canvas');
    canvas.id = 'student-canvas';
    canvas.width = canvas.height = 1;
    canvas.hidden = true;
    canvas.addEventListener('webglcontextlost', lost);
    old.replaceWith(canvas);
  }

  function lost(e) {
    e.preventDefault();
    pair.loseContext();
    freshCanvas();
    window.llumYoursLost = (window.llumYoursLost ?? 0) + 1;
    say('your shader took too long: the browser stopped it and lost its WebGL2 context (an endless loop?); fix it and compile again');
    window.llumDraw();
  }

  // What page.js asks while "your shaders" is ticked: draws the pair and the reference, or
  // says why not (page.js then draws the scene as usual).
  window.llumYours = {
    active: () => pair !== null && $('yours-on').checked && pair.compiled(),
    render() {
      const message = pair.draw(window.llumLab(), $('yours-reference').value);
      if (message !== '') {
        if (message !== drawError) say(message);
        drawError = message;
        return false;
      }
      drawError = '';
      // The program's stage, read at its first draw: its note after the interface's.
      const reading = pair.readingNotes();
      if (reading && !$('yours-notes').textContent.endsWith(reading))
        $('yours-notes').textContent = window.llumYoursCompiled.notes.concat([reading]).join('\n');
      return true;
    },
    source: () => pair,
    status: (ms) => `${pair.width() / 3}x${pair.height()} each view: yours, the reference (${pair.referenceShading()}), the difference; yours drawn in ${pair.pairMs().toFixed(1)} ms, all in ${ms.toFixed(0)} ms`,
    views: () => `0: yours\n1: reference, ${pair.referenceShading()}\n2: difference |yours - reference|\nheat map: largest difference ${pair.heatMapMax()}/255`,
    // A click on yours: the trace of that pixel, as `llum trace` writes it (StudentPair::trace);
    // on the reference or the heat map: which view it is.
    explain: (x, y) => {
      const w = pair.width() / 3, view = Math.floor(x / w);
      if (view !== 0) return `view ${view}: llum's reference and the difference are not traced; click yours (view 0), or untick "your shaders" to explain the reference's`;
      const text = pair.trace(window.llumLab(), x, y);
      window.llumYoursTraceMs = pair.traceMs();
      return text;
    },
  };

  function show(on) {
    $('yours').hidden = !on;
    store(STORE.shown, on ? '1' : '0');
    if (on && !compiledOnce) compileAndDraw();
    else window.llumDraw();
  }

  window.llumReady.then(() => {
    pair = new (window.llumModule().StudentPair)();
    window.llumStudentPair = () => pair;
    // `llum check --json` in the page (web/src/InPageCheck.h): the same JSON object, from the
    // same probes, reading and diagnosis compiled to wasm. The check runs on the page's one
    // thread: the Promise settles when it is done; an exercise is its file's JSON text.
    window.llumCheck = (vertex, fragment, exerciseJson = '') => new Promise((resolve, reject) => {
      setTimeout(() => {
        try {
          const out = JSON.parse(window.llumModule().checkPair(String(vertex), String(fragment),
            typeof exerciseJson === 'string' ? exerciseJson : JSON.stringify(exerciseJson)));
          if (out.error) reject(new Error(out.error));
          else resolve(out);
        } catch (e) {
          reject(e);
        }
      }, 0);
    });
    for (const s of STAGES) {
      const kept = localStorage.getItem(STORE[s]);
      $(`${s}-text`).value = kept ?? START[s];
      lastGood[s] = $(`${s}-text`).value;
      wireEditor(s);
    }
    $('student-canvas').addEventListener('webglcontextlost', lost);
    $('yours-reference').value = localStorage.getItem(STORE.reference) ?? 'auto';
    $('yours-reference').addEventListener('change', () => { store(STORE.reference, $('yours-reference').value); window.llumDraw(); });
    $('yours-draw').addEventListener('click', compileAndDraw);
    $('yours-start').addEventListener('click', () => {
      for (const s of STAGES) setText(s, START[s]);
      say('');
    });
    $('yours-on').addEventListener('change', () => show($('yours-on').checked));
    refresh();
    const on = localStorage.getItem(STORE.shown) === '1';
    $('yours-on').checked = on;
    if (on) show(true);
    window.llumYoursReady = true;
  });
})();
