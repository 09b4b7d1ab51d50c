// mirror_test.mjs: the page for everyone (tests/test_web_a11y.cpp checks what this writes): the
// accessible mirror beside the canvas, a finger on a phone, and the portrait layouts.
//
//   node mirror_test.mjs BUILD_WEB_DIR WORK_DIR [--shots=DIR] [--measure]
//
// WORK_DIR/a11y/: mirror.json (every element of the mirror, the spans the command window drew
// and the state, to compare), keys.json and key_before.png / key_after.png (the screen view
// before and after keys pressed in the mirror: Up, Shift+Up, PageUp on Kd's red, a value typed
// into the shininess, GL_FLAT chosen), axe.json (axe-core's WCAG 2.1 A and AA violations with the
// mirror closed, with it focused, and in an exercise), touch.json (a finger's drag on a number,
// a drag and a pinch in the world view, a long press on a colour, on a 412x915 touch screen),
// layouts.json (the window's rectangles and the lesson panel's widgets at 412x915 and 820x1180
// with lecture11 open). --shots=DIR: screenshots to look at (the two portrait layouts, the
// mirror focused). --measure: at 1920x1080, the time from a drag move to its frame with the
// mirror on and off, in alternating rounds, and the mirror's own cost per update (printed).
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const [buildDir, workDir, ...flags] = process.argv.slice(2);
const here = path.dirname(new URL(import.meta.url).pathname);
const flagValue = (name) => flags.filter((f) => f.startsWith(name + '=')).map((f) => f.slice(name.length + 1))[0];
const shots = flagValue('--shots');
const measure = flags.includes('--measure');
const deadline = 120000;  // generous: every wait is for an event
const out = path.join(workDir, 'a11y');
fs.mkdirSync(out, {recursive: true});
if (shots) fs.mkdirSync(shots, {recursive: true});

const types = {'.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm'};
const server = http.createServer((req, res) => {
  const file = path.join(buildDir, path.normalize(new URL(req.url, 'http://page').pathname));
  fs.readFile(file, (err, data) => {
    if (err) {
      res.writeHead(404);
      res.end();
      return;
    }
    res.writeHead(200, {'Content-Type': types[path.extname(file)] || 'application/octet-stream'});
    res.end(data);
  });
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const origin = `http://127.0.0.1:${server.address().port}`;
const browser = await puppeteer.launch({
  executablePath: process.env.GLTUTOR_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await browser.newPage();
const log = [];
page.on('console', (m) => log.push(m.text()));
page.on('pageerror', (e) => log.push('page error: ' + e.message));
const fail = (what) => {
  fs.writeFileSync(path.join(out, 'console.txt'), log.join('\n'));
  console.error('mirror_test: ' + what);
  process.exit(1);
};

async function load(query, viewport) {
  await page.setViewport(viewport);
  await page.goto(`${origin}/gltutor.html?${query}`);
  await page.waitForFunction(() => window.Module && Module.firstFrameTime && Module.mirror, {timeout: deadline})
      .catch(() => fail('no first frame (or no mirror) for ' + query));
  await settled();
}
const layout = async () => JSON.parse(await page.evaluate(() => Module.ccall('gltutor_layout_json', 'string', [], [])));
const frames = () => page.evaluate(() => Module.ccall('gltutor_frames', 'number', [], []));
const state = async () => JSON.parse(await page.evaluate(() => Module.ccall('gltutor_state_json', 'string', [], [])));
async function settled() {
  let last = await frames();
  const start = Date.now();
  for (;;) {
    await new Promise((r) => setTimeout(r, 300));
    const now = await frames();
    if (now === last) return;
    last = now;
    if (Date.now() - start > deadline) fail('the page never settles');
  }
}
async function save_screen(name, whole_window = 0) {
  const file = `/a11y-${name}.png`;
  await page.evaluate((f, w) => Module.ccall('gltutor_save_png', null, ['string', 'number'], [f, w]), file, whole_window);
  await page.waitForFunction((f) => {
    try { return Module.FS.stat(f).size > 0; } catch (e) { return false; }
  }, {timeout: deadline}, file).catch(() => fail('no PNG of ' + name));
  const bytes = await page.evaluate((f) => Array.from(Module.FS.readFile(f)), file);
  fs.writeFileSync(path.join(out, name + '.png'), Buffer.from(bytes));
}
// Every element of the mirror, as a screen reader is told it.
const mirrorElements = () => page.evaluate(() => [...document.querySelectorAll('#gltutor-mirror [data-key]')].map((e) => {
  const labels = e.labels ? [...e.labels].map((l) => l.textContent) : [];
  const attr = (a) => e.getAttribute(a);
  return {key: e.dataset.key, role: attr('role') || e.tagName.toLowerCase(), name: labels[0] || e.textContent,
          value: e.value === undefined ? null : e.value, now: attr('aria-valuenow'), min: attr('aria-valuemin'),
          max: attr('aria-valuemax'), text: attr('aria-valuetext'), checked: attr('aria-checked'),
          pressed: attr('aria-pressed'), disabled: attr('aria-disabled') === 'true',
          help: e.getAttribute('aria-describedby') ? document.getElementById(attr('aria-describedby')).textContent : ''};
}));
const liveText = () => page.evaluate(() => document.getElementById('gltutor-live').textContent);
const canvasLabel = () => page.evaluate(() => document.getElementById('canvas').getAttribute('aria-label'));
const element = (key) => `#gltutor-mirror [data-key="${key}"]`;
async function axe(label) {
  await page.addScriptTag({path: path.join(here, 'node_modules/axe-core/axe.min.js')});
  const r = await page.evaluate(async () => {
    const res = await axe.run(document, {runOnly: {type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']}});
    return {violations: res.violations.map((v) => ({id: v.id, impact: v.impact, help: v.help,
                                                     nodes: v.nodes.map((n) => n.target.join(' ') + ': ' + n.failureSummary)})),
            passes: res.passes.length, incomplete: res.incomplete.map((v) => v.id)};
  });
  return {label, ...r};
}

// ---- the mirror beside every drawn number; keys in it move the picture --------------------
await load('fresh=1', {width: 1280, height: 800});
{
  const l = await layout();
  fs.writeFileSync(path.join(out, 'mirror.json'), JSON.stringify({
    spans: l.spans, elements: await mirrorElements(), state: await state(), live: await liveText(), canvas: await canvasLabel(),
  }));
}
const axeRuns = [];
axeRuns.push(await axe('the mirror off the screen, the canvas focused'));
{
  await save_screen('key_before');
  const before = await state();
  const undo0 = (await layout()).undo_depth;
  await page.focus(element('material.front.diffuse#0'));
  await settled();
  const focusedInCode = (await layout()).focus;
  if (shots) await page.screenshot({path: path.join(shots, 'mirror_focused.png')});
  axeRuns.push(await axe('the mirror focused (slid in)'));
  const presses = [];
  const press = async (key, shift) => {
    if (shift) await page.keyboard.down('Shift');
    await page.keyboard.press(key);
    if (shift) await page.keyboard.up('Shift');
    await settled();
    const s = await state();
    const el = (await mirrorElements()).find((e) => e.key === 'material.front.diffuse#0');
    presses.push({key, shift: !!shift, kd: s.material.front.diffuse[0], undo_depth: (await layout()).undo_depth,
                  now: el.now, text: el.text, value: el.value});
  };
  await press('ArrowUp');
  await press('ArrowUp', true);
  await press('PageUp');
  await press('ArrowDown');
  await save_screen('key_after');
  const keyed = await state();
  // A value typed into the shininess, then one that is not a number.
  await page.focus(element('material.front.shininess#0'));
  await page.evaluate((sel) => { document.querySelector(sel).select(); }, element('material.front.shininess#0'));
  await page.keyboard.type('77.5');
  await page.keyboard.press('Enter');
  await settled();
  const typed = (await state()).material.front.shininess;
  await page.evaluate((sel) => { document.querySelector(sel).select(); }, element('material.front.shininess#0'));
  await page.keyboard.type('lots');
  await page.keyboard.press('Enter');
  await settled();
  const refused = {shininess: (await state()).material.front.shininess, live: await liveText(), error: (await layout()).error};
  // The actions: Undo's button takes the last step back, as Ctrl+Z.
  const undoKey = (await mirrorElements()).find((e) => e.role === 'button' && e.name.startsWith('Undo')).key;
  await page.click(element(undoKey));
  await settled();
  const undone = (await state()).material.front.shininess;
  // Esc goes back to the canvas; its keys are the tutor's again.
  await page.focus(element('material.front.diffuse#0'));
  await page.keyboard.press('Escape');
  const backToCanvas = await page.evaluate(() => document.activeElement.id);
  fs.writeFileSync(path.join(out, 'keys.json'), JSON.stringify({
    before, undo_depth_before: undo0, focus_in_code: focusedInCode, presses, keyed, typed, refused, undone,
    back_to_canvas: backToCanvas, canvas: await canvasLabel(),
  }));
}

// ---- an exercise: the live region speaks the score and the verdict ------------------------
await load('fresh=1&lesson=lecture11&step=5', {width: 1280, height: 800});
{
  const l = await layout();
  const check = (await mirrorElements()).find((e) => e.role === 'button' && e.name.startsWith('Check'));
  await page.focus(element(check.key));  // as a keyboard or a screen reader presses it
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.querySelector('#gltutor-live .gltutor-verdict').textContent !== '',
                             {timeout: deadline}).catch(() => fail('no verdict in the live region'));
  await settled();
  axeRuns.push(await axe('an exercise, checked'));
  fs.writeFileSync(path.join(out, 'lesson.json'), JSON.stringify({
    lesson: (await layout()).lesson, before: l.lesson, live: await liveText(), canvas: await canvasLabel(),
    score: await page.evaluate(() => document.querySelector('#gltutor-live .gltutor-score').textContent),
    verdict: await page.evaluate(() => document.querySelector('#gltutor-live .gltutor-verdict').textContent),
  }));
}
fs.writeFileSync(path.join(out, 'axe.json'), JSON.stringify(axeRuns));

// ---- a finger on a phone ------------------------------------------------------------------
await load('fresh=1', {width: 412, height: 915, hasTouch: true, isMobile: true, deviceScaleFactor: 1});
{
  const cdp = await page.createCDPSession();
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', {
    type, touchPoints: points.map(([x, y], id) => ({x, y, id, radiusX: 4, radiusY: 4, force: 1})),
  });
  const centre = (r) => [r[0] + r[2] / 2, r[1] + r[3] / 2];
  let l = await layout();
  const kd = l.spans.find((s) => s.path === 'material.front.diffuse' && s.component === 0);
  const before = await state();
  const [x, y] = centre(kd.rect);
  await touch('touchStart', [[x, y]]);
  for (let d = 10; d <= 50; d += 10) {
    await touch('touchMove', [[x + d, y]]);
    await settled();
  }
  await touch('touchEnd', []);
  await settled();
  l = await layout();
  const dragged = {before: before.material.front.diffuse[0], after: (await state()).material.front.diffuse[0],
                   undo_depth: l.undo_depth, dragging: l.dragging};
  // One finger in the world view orbits it; two fingers spreading zoom it.
  const cam0 = l.world_camera;
  const [wx, wy] = centre(l.world);
  await touch('touchStart', [[wx, wy]]);  // and moving at once (held still, it would be a long press)
  for (let d = 15; d <= 60; d += 15) {
    await touch('touchMove', [[wx + d, wy]]);
    await settled();
  }
  await touch('touchEnd', []);
  await settled();
  const cam1 = (await layout()).world_camera;
  await touch('touchStart', [[wx - 20, wy], [wx + 20, wy]]);
  await settled();
  for (let d = 20; d <= 80; d += 20) {
    await touch('touchMove', [[wx - 20 - d, wy], [wx + 20 + d, wy]]);
    await settled();
  }
  await touch('touchEnd', []);
  await settled();
  const cam2 = (await layout()).world_camera;
  // A finger held still on a colour: its picker.
  l = await layout();
  const kd2 = l.spans.find((s) => s.path === 'material.front.diffuse' && s.component === 1);
  const [px, py] = centre(kd2.rect);
  const presses = await page.evaluate(() => Module.touchInput.long_presses);
  await touch('touchStart', [[px, py]]);
  await page.waitForFunction((n) => Module.touchInput.long_presses > n, {timeout: deadline}, presses)
      .catch(() => fail('no long press'));
  await settled();
  const picker = (await layout()).picking_colour;
  await touch('touchEnd', []);
  await settled();
  fs.writeFileSync(path.join(out, 'touch.json'), JSON.stringify({
    dragged, cam0, cam1, cam2, picker, counts: await page.evaluate(() => Module.touchInput),
  }));
}

// ---- portrait layouts with a lesson open --------------------------------------------------
{
  const layouts = [];
  for (const [w, h] of [[412, 915], [820, 1180]]) {
    await load('fresh=1&lesson=lecture11&step=5', {width: w, height: h, hasTouch: true, isMobile: true, deviceScaleFactor: 1});
    const l = await layout();
    layouts.push({size: [w, h], window: l.window, screen: l.screen, world: l.world, command: l.command, stacked: l.stacked,
                  code_font_px: l.code_font_px, lesson: l.lesson, spans: l.spans.map((s) => s.rect),
                  code_width: await page.evaluate(() => 0)});
    if (shots) await page.screenshot({path: path.join(shots, `lecture11_${w}x${h}.png`)});
  }
  fs.writeFileSync(path.join(out, 'layouts.json'), JSON.stringify(layouts));
}

// ---- the cost: frames with the mirror on and off ------------------------------------------
if (measure) {
  await load('fresh=1', {width: 1920, height: 1080});
  const l = await layout();
  const kd = l.spans.find((s) => s.path === 'material.front.diffuse' && s.component === 0);
  const [x, y] = [kd.rect[0] + kd.rect[2] / 2, kd.rect[1] + kd.rect[3] / 2];
  const times = {on: [], off: []};
  const p = (a, q) => { const s = [...a].sort((m, n) => m - n); return s[Math.min(s.length - 1, Math.floor(q * s.length))]; };
  let cost = null;
  for (let round = 0; round < 6; ++round) {
    const side = round % 2 ? 'off' : 'on';
    await page.evaluate((on) => Module.ccall('gltutor_a11y_enable', null, ['number'], [on]), side === 'on' ? 1 : 0);
    await page.mouse.move(x, y);
    await settled();
    await page.mouse.down();
    await settled();
    if (side === 'on') await page.evaluate(() => Module.ccall('gltutor_a11y_stats', 'string', [], []));  // from here
    for (let i = 1; i <= 40; ++i) {
      const n = await frames();
      const t0 = await page.evaluate(() => performance.now());
      await page.mouse.move(x + (i % 2 ? 3 : -3) * i, y);
      const t1 = await page.evaluate((n0) => new Promise((res) => {
        const f = () => (Module.ccall('gltutor_frames', 'number', [], []) > n0 ? res(performance.now()) : requestAnimationFrame(f));
        f();
      }), n);
      times[side].push(t1 - t0);
    }
    if (side === 'on') cost = JSON.parse(await page.evaluate(() => Module.ccall('gltutor_a11y_stats', 'string', [], [])));
    await page.mouse.up();
    await settled();
  }
  const row = (side) => `${side.padEnd(4)} median ${p(times[side], 0.5).toFixed(1)} ms  p95 ${p(times[side], 0.95).toFixed(1)} ms  (${times[side].length} moves)`;
  console.log('drag move to its frame at 1920x1080, the mirror on and off (alternating rounds):');
  console.log('  ' + row('on'));
  console.log('  ' + row('off'));
  console.log(`  ratio of medians on/off ${(p(times.on, 0.5) / p(times.off, 0.5)).toFixed(3)}, of p95 ${(p(times.on, 0.95) / p(times.off, 0.95)).toFixed(3)}`);
  console.log(`the mirror's own update per frame (build, compare, DOM): median ${cost.p50_ms.toFixed(3)} ms, p95 ${cost.p95_ms.toFixed(3)} ms over ${cost.updates} updates`);
  fs.writeFileSync(path.join(out, 'measure.json'), JSON.stringify({times, cost}));
}

fs.writeFileSync(path.join(out, 'console.txt'), log.join('\n'));
await browser.close();
server.close();
