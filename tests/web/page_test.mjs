// page_test.mjs: drives the gltutor web page in Debian's headless Chromium, as a student would,
// and writes what it saw for the C++ test (tests/test_web.cpp) to check against `gltutor render`
// and `gltutor export`.
//
//   node page_test.mjs BUILD_WEB_DIR WORK_DIR [--measure] [--screenshots] [--measure-only]
//                      [--no-tests] [--baseline=OTHER_BUILD_WEB_DIR] [--variant=LABEL:QUERY]... [--rounds=N]
//                      [--query=QUERY]...
//
// WORK_DIR/states/*.json: states to open in the page (as the file chooser does); for each, the
// page's screen view is saved as a PNG (as F12 does) into WORK_DIR/page/NAME.png, with the
// layout it was drawn in (NAME.layout.json). WORK_DIR/shaders/*.json: students' shaders the
// page's renderer builds, what it said into WORK_DIR/page/NAME.build.json. A WebGL context lost
// and restored with a student's shader open (context.json, context_restored.png; shader_page.png,
// the Shader page after it, the shader broken). Then, on the default lightmaterial state: a drag
// on a number (drag.json, drag_before.png, drag_after.png; drag_shown.png, what the browser shows
// after it, beside drag_window.png, the whole window the page drew; resized_*.png, the same
// after a resize) and Ctrl+C (copied.c, what reached the
// system clipboard). --measure: at 1280x800, the CPU of every Chromium process while the page
// is idle, per pointer move over the command window's empty part (a hover) and per move of a
// drag on material_Kd[0], each move followed by one animation frame, and frames drawn per move,
// beside a blank page, an empty requestAnimationFrame loop and a canvas that presents a frame
// per move and draws nothing else, the least a drawn move costs (measure.json, and a table on
// standard output). --baseline=DIR measures another build of the page in the same run, rounds
// alternating (the "before" of a change); --variant=LABEL:QUERY this build again with more of
// the address (say present=blit); --query=QUERY adds to every page's address, the baseline's
// too (say model=teapot, lightposition's model, in lightmaterial); --no-tests skips the tests, --measure-only is both. --screenshots: both tutors,
// normal and lecture mode, and an exercise in each compare mode (WORK_DIR/screenshots/). The
// lesson: ?lesson=lecture11&step=4, then the shininess exercise scored, checked and solved by
// dragging (lesson.json, lesson_passed.png); --lesson-only runs only that part, --no-lesson all
// the tests but it.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const [buildDir, workDir, ...flags] = process.argv.slice(2);
const here = path.dirname(new URL(import.meta.url).pathname);
const badObj = path.join(here, '../data/bad_obj/index-out-of-range.obj');
const goodObj = ['al.obj', 'al.mtl'].map((f) => path.join(here, '../../data/models', f));
const measureOnly = flags.includes('--measure-only');
const noTests = measureOnly || flags.includes('--no-tests');
const measure = measureOnly || flags.includes('--measure');
const flagValue = (name) => flags.filter((f) => f.startsWith(name + '=')).map((f) => f.slice(name.length + 1));
const baselineDir = flagValue('--baseline')[0];
const rounds = Number(flagValue('--rounds')[0] || 3);
const screenshots = flags.includes('--screenshots');
const lessonOnly = flags.includes('--lesson-only');  // only the lesson's part (WebPage.ScoresAndSolvesAnExercise)
const noLesson = flags.includes('--no-lesson');      // all the tests but the lesson's part
const deadline = 120000;  // generous: CI's machine is busy; every wait is for an event

const types = {'.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm'};
// The measurements' references: a blank page, one that does nothing in every animation frame,
// and the least a drag move can cost: a WebGL 2 canvas of the page's size and attributes that
// presents one frame per pointer move, clearing one pixel (what any frame the page draws pays
// the browser and software WebGL, whatever it draws).
const referencePages = {
  '/blank.html': '<!doctype html><title>blank</title>',
  '/raf.html': '<!doctype html><title>raf</title><script>const f = () => requestAnimationFrame(f); f();</script>',
  '/present.html': `<!doctype html><title>present</title><style>body{margin:0;overflow:hidden}</style>
<canvas id=c width=1280 height=800 style="width:1280px;height:800px"></canvas><script>
const gl = document.getElementById('c').getContext('webgl2',
  {alpha: false, depth: true, stencil: false, antialias: false, preserveDrawingBuffer: true});
gl.enable(gl.SCISSOR_TEST);
gl.scissor(0, 0, 1, 1);
let n = 0, pending = false;
addEventListener('pointermove', () => {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => {
    pending = false;
    gl.clearColor((++n % 7) / 7, 0.5, 0.2, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
  });
});
</script>`,
};
const server = http.createServer((req, res) => {
  let url = path.normalize(new URL(req.url, 'http://page').pathname);
  if (referencePages[url]) {
    res.writeHead(200, {'Content-Type': 'text/html'});
    res.end(referencePages[url]);
    return;
  }
  let root = buildDir;
  if (baselineDir && url.startsWith('/baseline/')) {  // the other build measured beside this one
    root = baselineDir;
    url = url.slice('/baseline'.length);
  }
  const file = path.join(root, url);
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
await page.setViewport({width: 1280, height: 800});
const log = [];
page.on('console', (m) => log.push(m.text()));
page.on('pageerror', (e) => log.push('page error: ' + e.message));

const downloads = path.join(workDir, 'downloads');
fs.mkdirSync(downloads, {recursive: true});
const cdp = await browser.target().createCDPSession();
await cdp.send('Browser.setDownloadBehavior', {behavior: 'allow', downloadPath: downloads, eventsEnabled: true});
cdp.on('Browser.downloadWillBegin', (e) => log.push('download: ' + e.suggestedFilename));
// The clipboard, for reading back what Ctrl+C put there. (Puppeteer's overridePermissions would
// deny every other permission, downloads after the first among them.)
for (const name of ['clipboard-read', 'clipboard-write'])
  await cdp.send('Browser.setPermission', {permission: {name}, setting: 'granted', origin});
const out = path.join(workDir, 'page');
fs.mkdirSync(out, {recursive: true});
const fail = (what) => {
  fs.writeFileSync(path.join(out, 'console.txt'), log.join('\n'));
  console.error('page_test: ' + what);
  process.exit(1);
};

async function load(query, dir = '') {
  const t0 = Date.now();
  await page.goto(`${origin}${dir}/gltutor.html?${query}`);
  await page.waitForFunction(() => window.Module && Module.firstFrameTime, {timeout: deadline})
      .catch(() => fail('no first frame'));
  return {wall_ms: Date.now() - t0, page_ms: await page.evaluate(() => Module.firstFrameTime)};
}
const layout = async () => JSON.parse(await page.evaluate(() => Module.ccall('gltutor_layout_json', 'string', [], [])));
const frames = () => page.evaluate(() => Module.ccall('gltutor_frames', 'number', [], []));
// UI builds so far (a frame is built once, or twice when an edit came in the middle of its layout);
// NaN from a build of the page that did not count them (an older --baseline).
const builds = () => page.evaluate(() => (Module._gltutor_builds ? Module.ccall('gltutor_builds', 'number', [], []) : NaN));
const state = async () => JSON.parse(await page.evaluate(() => Module.ccall('gltutor_state_json', 'string', [], [])));
// Waits until the page has drawn and stopped drawing (no frame in 300 ms): the UI settled.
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
// The screen view as F12 saves it (or the whole window): a PNG in the page's file system, read
// out of it.
async function save_screen(name, whole_window = 0) {
  const file = `/test-${name}.png`;
  await page.evaluate((f, w) => Module.ccall('gltutor_save_png', null, ['string', 'number'], [f, w]), file, whole_window);
  await page.waitForFunction((f) => {
    try { return Module.FS.stat(f).size > 0; } catch (e) { return false; }
  }, {timeout: deadline}, file).catch(() => fail('no PNG of ' + name));
  const bytes = await page.evaluate((f) => Array.from(Module.FS.readFile(f)), file);
  fs.writeFileSync(path.join(out, name + '.png'), Buffer.from(bytes));
  fs.writeFileSync(path.join(out, name + '.layout.json'), JSON.stringify(await layout()));
}
const span = (l, p, c) => l.spans.find((s) => s.path === p && s.component === c);
const centre = (r) => [r[0] + r[2] / 2, r[1] + r[3] / 2];

if (!noTests && !lessonOnly) {
  await load('fresh=1');
  await settled();

  // ---- students' shaders built by the page's renderer: their diagnostics ----------------------
  // WORK_DIR/shaders/NAME.json ({vertex, fragment}) -> page/NAME.build.json, what the Shader page
  // would list: whether it built, and each message at the student's line.
  const shadersDir = path.join(workDir, 'shaders');
  for (const f of fs.existsSync(shadersDir) ? fs.readdirSync(shadersDir).sort() : []) {
    const sh = JSON.parse(fs.readFileSync(path.join(shadersDir, f), 'utf8'));
    const built = await page.evaluate(
        (v, fr) => Module.ccall('gltutor_shader_build', 'string', ['string', 'string'], [v, fr]), sh.vertex, sh.fragment);
    fs.writeFileSync(path.join(out, path.basename(f, '.json') + '.build.json'), built);
  }

  // ---- states opened as the file chooser opens them -------------------------------------------
  // (a student's shader among them, one whose loop never ends too: the page draws it, cut, and
  // opens the next state after it)
  const statesDir = path.join(workDir, 'states');
  for (const f of fs.existsSync(statesDir) ? fs.readdirSync(statesDir).sort() : []) {
    const name = path.basename(f, '.json');
    const text = fs.readFileSync(path.join(statesDir, f), 'utf8');
    await page.evaluate((n, t) => {
      try { Module.FS.mkdir('/uploads'); } catch (e) {}
      Module.FS.writeFile('/uploads/' + n + '.json', t);
      Module.ccall('gltutor_open', null, ['string'], ['/uploads/' + n + '.json']);
    }, name, text);
    await settled();
    const l = await layout();
    if (l.status_is_error) fail(`${name}: ${l.status}`);
    await save_screen(name);
  }

  // ---- a lost WebGL context: the page says so, and when it is back, starts again from the ------
  // session, drawing the same state (a student's shader: its program built again). context.json:
  // the message, the state before and after; context_restored.png: the screen view after.
  {
    const shaderState = fs.existsSync(statesDir) ? fs.readdirSync(statesDir).sort().find((f) => f.includes('shader_lecture_phong')) : null;
    if (shaderState) {
      await page.evaluate((t) => {
        Module.FS.writeFile('/uploads/before-loss.json', t);
        Module.ccall('gltutor_open', null, ['string'], ['/uploads/before-loss.json']);
      }, fs.readFileSync(path.join(statesDir, shaderState), 'utf8'));
      await settled();
      const before = await state();
      await page.evaluate(() => {
        // The context the page draws with: the hidden canvas's on software WebGL, else the shown one's.
        const gl = [...document.querySelectorAll('canvas')].map((c) => c.getContext('webgl2')).find((g) => g);
        window.gltutorLoseContext = gl.getExtension('WEBGL_lose_context');
        window.gltutorLoseContext.loseContext();
      });
      await page.waitForFunction(() => getComputedStyle(document.getElementById('gltutor-lost')).display !== 'none',
                                 {timeout: deadline}).catch(() => fail('no message when the WebGL context was lost'));
      const message = await page.evaluate(() => document.getElementById('gltutor-lost').textContent);
      const started = page.waitForNavigation({timeout: deadline});
      await page.evaluate(() => window.gltutorLoseContext.restoreContext());
      await started.catch(() => fail('the page did not start again when the WebGL context came back'));
      await page.waitForFunction(() => window.Module && Module.firstFrameTime, {timeout: deadline})
          .catch(() => fail('no first frame after the WebGL context came back'));
      await settled();
      const after = await state();
      await save_screen('context_restored');
      fs.writeFileSync(path.join(out, 'context.json'), JSON.stringify({message, before, after, url: page.url()}));
      // For a look: the Shader page (h) on the page, with that shader made to fail at line 5.
      const broken = JSON.parse(fs.readFileSync(path.join(statesDir, shaderState), 'utf8'));
      broken.shader.fragment = 'varying vec3 eye_point;\nvarying vec3 eye_normal;\nvoid main()\n{\n' +
                               '    gl_FragColor = vec4(undeclared_colour, 1.0);\n}\n';
      await page.evaluate((t) => {
        try { Module.FS.mkdir('/uploads'); } catch (e) {}  // a new page: its file system is new too
        Module.FS.writeFile('/uploads/broken-shader.json', t);
        Module.ccall('gltutor_open', null, ['string'], ['/uploads/broken-shader.json']);
      }, JSON.stringify(broken));
      await settled();
      await page.keyboard.press('h');
      await settled();
      await page.screenshot({path: path.join(out, 'shader_page.png')});
    }
  }

  // ---- a drag on a number, and Ctrl+C -------------------------------------------------------
  await load('fresh=1');
  await settled();
  let l = await layout();
  const kd = span(l, 'material.front.diffuse', 0);
  if (!kd) fail('no material.front.diffuse span: ' + JSON.stringify(l.spans.slice(0, 3)));
  await save_screen('drag_before');
  const [x, y] = centre(kd.rect);
  await page.mouse.move(x, y);
  await settled();
  await page.mouse.down();
  await settled();  // the frame that sees the press starts the drag
  for (let d = 10; d <= 60; d += 10) {
    await page.mouse.move(x + d, y);
    await settled();
  }
  await page.mouse.up();
  await settled();
  l = await layout();
  const after = span(l, 'material.front.diffuse', 0);
  // What the browser shows after the drag's frames, each of which drew only what it changed,
  // beside what the page drew (the whole window as its GL context holds it).
  await page.screenshot({path: path.join(out, 'drag_shown.png')});
  await save_screen('drag_window', 1);
  // And after a resize of the page, which gives both canvases a new size.
  await page.setViewport({width: 1440, height: 900});
  await settled();
  await page.screenshot({path: path.join(out, 'resized_shown.png')});
  await save_screen('resized_window', 1);
  await page.setViewport({width: 1280, height: 800});
  await settled();
  await save_screen('drag_after');
  fs.writeFileSync(path.join(out, 'drag.json'), JSON.stringify({
    before: kd.text, after: after.text, undo_depth: l.undo_depth, state: await state(),
    present: await page.evaluate(() => Module.ccall('gltutor_present', 'string', [], [])),
  }));

  await page.keyboard.down('Control');
  await page.keyboard.press('c');
  await page.keyboard.up('Control');
  await page.waitForFunction(() => Module.lastCopied, {timeout: deadline}).catch(() => fail('Ctrl+C copied nothing'));
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  fs.writeFileSync(path.join(out, 'copied.c'), copied);
  fs.writeFileSync(path.join(out, 'copied.json'), JSON.stringify({screen: (await layout()).screen, state: await state()}));

  // ---- downloads: what F12, Ctrl+E and Ctrl+S save, each after its dialog -------------------
  const downloaded = async (re) => {
    const start = Date.now();
    for (;;) {
      const f = fs.readdirSync(downloads).find((n) => re.test(n) && !n.endsWith('.crdownload'));
      if (f) return f;
      if (Date.now() - start > deadline) fail('no download like ' + re + '; the page says: ' + (await layout()).status);
      await new Promise((r) => setTimeout(r, 200));
    }
  };
  const chord = async (mod, key) => {
    if (mod) await page.keyboard.down(mod);
    await page.keyboard.press(key);
    if (mod) await page.keyboard.up(mod);
  };
  const saved = {};
  for (const [mod, key, title, re] of [[null, 'F12', 'Save screen view', /^gltutor-screen-\d+\.png$/],
                                       ['Control', 'e', 'Export', /\.c$/], ['Control', 's', 'Save session', /\.json$/]]) {
    await chord(mod, key);
    // The dialog, with its file name field taking the keys (as the desktop's test waits).
    await page.waitForFunction((t) => {
      const j = JSON.parse(Module.ccall('gltutor_layout_json', 'string', [], []));
      return j.dialog.startsWith(t) && j.text_input;
    }, {timeout: deadline}, title).catch(() => fail(key + ' opened no dialog'));
    await settled();
    await page.keyboard.press('Enter');
    saved[key] = await downloaded(re);
    await settled();
  }
  fs.writeFileSync(path.join(out, 'downloads.json'), JSON.stringify(saved));

  // ---- bad input and the file chooser ----------------------------------------------------------
  const before = JSON.stringify(await state());
  await page.evaluate(() => {
    try { Module.FS.mkdir('/uploads'); } catch (e) {}
    Module.FS.writeFile('/uploads/broken.json', '{"tutor": "lightmaterial", "material": {"front": {"diffuse": [0.5, 2');
    Module.ccall('gltutor_open', null, ['string'], ['/uploads/broken.json']);
  });
  await settled();
  l = await layout();
  const bad_state = {status: l.status, error: l.status_is_error, unchanged: JSON.stringify(await state()) === before};
  // The file chooser reads the file, then opens it: wait for what it says.
  const status_after = async (prev) => {
    await page.waitForFunction((p) => JSON.parse(Module.ccall('gltutor_layout_json', 'string', [], [])).status !== p,
                               {timeout: deadline}, prev).catch(() => fail('the file chooser opened nothing'));
    await settled();
  };
  let prev = l.status;
  await (await page.$('#gltutor-open')).uploadFile(badObj);
  await status_after(prev);
  l = await layout();
  const bad_obj = {status: l.status, error: l.status_is_error, unchanged: JSON.stringify(await state()) === before};
  fs.writeFileSync(path.join(out, 'bad_input.json'), JSON.stringify({bad_state, bad_obj}));

  // ---- the session comes back on the next visit ------------------------------------------------
  await page.evaluate(() => Module.ccall('gltutor_page_hidden', null, [], []));
  const kept = await state();
  await load('');
  await settled();
  fs.writeFileSync(path.join(out, 'restored.json'), JSON.stringify({kept, restored: await state()}));

  // ---- an OBJ with its MTL, chosen with the browser's file chooser -----------------------------
  await (await page.$('#gltutor-open')).uploadFile(...goodObj);
  await page.waitForFunction(() => JSON.parse(Module.ccall('gltutor_state_json', 'string', [], [])).model.name.includes('uploads'),
                             {timeout: deadline}).catch(() => fail('the chosen OBJ did not open'));
  await settled();
  l = await layout();
  const good_obj = {status: l.status, error: l.status_is_error, model: (await state()).model};
  fs.writeFileSync(path.join(out, 'good_obj.json'), JSON.stringify(good_obj));
}

// ---- a lesson: opened on step 4 from the address, then an exercise solved as a student would -
// lesson.json: the step the address opened; on the shininess exercise (one free number), Check
// at the start (the verdict, the mean, the term), a hint, a drag on a locked number (it must not
// move), the student's drags on the free number, each released and followed by the live score,
// until the live score passes, and Check again; the state at the start and at the end, for the
// C++ test to grade on the desktop. lesson_passed.png: the page after passing.
if (!noTests && !noLesson) {
  const lessonOf = async () => (await layout()).lesson;
  // A click as ImGui sees one: the pointer there, pressed and released in frames of their own.
  const click = async (rect) => {
    const [cx, cy] = centre(rect);
    await page.mouse.move(cx, cy);
    await settled();
    await page.mouse.down();
    await settled();
    await page.mouse.up();
    await settled();
  };
  // Drags a number dx pixels and releases it: one edit, scored when it ends (the live score).
  const dragBy = async (rect, dx) => {
    const [cx, cy] = centre(rect);
    await page.mouse.move(cx, cy);
    await settled();
    await page.mouse.down();
    await settled();
    const steps = Math.max(1, Math.round(Math.abs(dx) / 5));
    for (let i = 1; i <= steps; ++i) {
      await page.mouse.move(cx + (dx * i) / steps, cy);
      await settled();
    }
    await page.mouse.up();
    await settled();
  };
  // Waits until the lesson's layout says what `ok` wants (Check and the live score run in a frame).
  const lessonUntil = async (ok, what) => {
    const start = Date.now();
    for (;;) {
      const ls = await lessonOf();
      if (ls && ok(ls)) return ls;
      if (Date.now() - start > deadline) fail('the lesson never showed ' + what + ': ' + JSON.stringify(ls));
      await new Promise((r) => setTimeout(r, 200));
    }
  };
  const shininess = async () => span(await layout(), 'material.front.shininess', 0);
  const result = {};

  await load('fresh=1&lesson=lecture11&step=4');
  await settled();
  let ls = await lessonUntil((x) => x.step > 0, 'a step');
  result.opened = {step: ls.step, steps: ls.steps, title: ls.title};

  // Next > until the shininess exercise, as a student clicks through the lesson.
  for (let guard = 0; !ls.title.startsWith('Exercise: shininess'); ++guard) {
    if (guard > 20 || !ls.items.next) fail('no shininess exercise after step ' + ls.step);
    await click(ls.items.next);
    ls = await lessonOf();
  }
  ls = await lessonUntil((x) => x.live_mean !== undefined, 'a live score');
  result.exercise = {step: ls.step, title: ls.title, pass: ls.pass};
  result.start_state = await state();
  const startShininess = (await shininess()).text;

  await click(ls.items.check);
  ls = await lessonUntil((x) => x.verdict !== '', 'a verdict');
  result.before = {live_mean: ls.live_mean, verdict: ls.verdict, passed: ls.passed, check_mean: ls.check_mean,
                   term: ls.check_term, shininess: startShininess};
  await click(ls.items.hint);
  ls = await lessonUntil((x) => x.hints.length > 0, 'a hint');
  result.hints = ls.hints;

  // A locked number: the diffuse red, dragged 60 pixels as the free one would be.
  let l = await layout();
  const locked = span(l, 'material.front.diffuse', 0);
  if (!locked) fail('no material.front.diffuse span in the exercise');
  const stateBefore = await state();
  await dragBy(locked.rect, 60);
  l = await layout();
  result.locked = {path: 'material.front.diffuse', locked: locked.locked, before: locked.text,
                   after: span(l, 'material.front.diffuse', 0).text, undo_depth: l.undo_depth,
                   state_unchanged: JSON.stringify(await state()) === JSON.stringify(stateBefore), error: l.error};

  // The free number: drag it, look at the score, and go on the way it got better (back, and in
  // smaller moves, when a drag made it worse), until the live score passes.
  result.drags = [];
  let dx = 30, best = ls.live_mean;
  for (let n = 0; ; ++n) {
    if (n > 40) fail('the live score never passed: ' + JSON.stringify(result.drags));
    const before = (await lessonOf()).live_scores;
    await dragBy((await shininess()).rect, dx);
    ls = await lessonUntil((x) => x.live_scores > before, 'a live score after the drag');
    result.drags.push({dx, shininess: (await shininess()).text, live_mean: ls.live_mean});
    if (ls.live_mean <= ls.pass) break;
    if (ls.live_mean > best) dx = -Math.sign(dx) * Math.max(5, Math.abs(dx) / 2);
    best = Math.min(best, ls.live_mean);
  }
  await click(ls.items.check);
  ls = await lessonUntil((x) => x.passed || x.check_mean !== result.before.check_mean, 'a second verdict');
  l = await layout();
  result.after = {live_mean: ls.live_mean, verdict: ls.verdict, passed: ls.passed, check_mean: ls.check_mean,
                  term: ls.check_term, shininess: (await shininess()).text, undo_depth: l.undo_depth};
  result.end_state = await state();
  await page.mouse.move(5, 5);  // the pointer off the widgets, for the picture
  await settled();
  await page.screenshot({path: path.join(out, 'lesson_passed.png')});
  fs.writeFileSync(path.join(out, 'lesson.json'), JSON.stringify(result, null, 1));
}

// ---- measurements ---------------------------------------------------------------------------
if (measure) {
  // The CPU of every Chromium process (browser, renderer, GPU: software WebGL runs in the last),
  // from /proc, in ms, by process type, and two parts of the GPU process's by thread.
  const processes = () => {
    const root = String(browser.process().pid);
    const all = fs.readdirSync('/proc').filter((p) => /^\d+$/.test(p));
    const parent = {};
    for (const p of all) {
      try { parent[p] = fs.readFileSync(`/proc/${p}/stat`, 'utf8').split(') ')[1].split(' ')[1]; } catch (e) {}
    }
    const mine = new Set([root]);
    for (let grew = true; grew;) {
      grew = false;
      for (const p of all) if (!mine.has(p) && mine.has(parent[p])) { mine.add(p); grew = true; }
    }
    return [...mine];
  };
  const kind = (p) => {
    try {
      const m = fs.readFileSync(`/proc/${p}/cmdline`, 'utf8').match(/--type=([a-z-]+)/);
      return m ? (m[1] === 'gpu-process' ? 'gpu' : m[1]) : 'browser';
    } catch (e) { return 'gone'; }
  };
  const ticks = (stat) => {  // utime + stime of a /proc .../stat, in ms (10 ms ticks)
    const f = stat.slice(stat.lastIndexOf(') ') + 2).split(' ');
    return (Number(f[11]) + Number(f[12])) * 10;
  };
  // Of the GPU process, by its threads' names: software WebGL's rasteriser (SwiftShader's
  // worker threads, "Thread<00>", ...) and the display compositor (viz).
  const gpuThread = (name) => (/^Thread<\d+>$/.test(name) ? 'gpu rasteriser' : /^VizCompositor/.test(name) ? 'gpu compositor' : null);
  const cpu = () => {
    const by = {all: 0};
    for (const p of processes()) {
      try {
        const ms = ticks(fs.readFileSync(`/proc/${p}/stat`, 'utf8'));
        const k = kind(p);
        by[k] = (by[k] || 0) + ms;
        by.all += ms;
        if (k !== 'gpu') continue;
        for (const t of fs.readdirSync(`/proc/${p}/task`)) {
          try {
            const st = fs.readFileSync(`/proc/${p}/task/${t}/stat`, 'utf8');
            const part = gpuThread(st.slice(st.indexOf('(') + 1, st.lastIndexOf(')')));
            if (part) by[part] = (by[part] || 0) + ticks(st);
          } catch (e) {}  // a thread that ended meanwhile
        }
      } catch (e) {}
    }
    return by;
  };
  const diff = (a, b, per) => {
    const d = {};
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) d[k] = ((b[k] || 0) - (a[k] || 0)) / per;
    return d;
  };
  const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
  const animationFrame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  const idleSeconds = 6, moves = 150;

  // Cores used while nothing happens, after the page has settled.
  async function idle(reference = false) {
    const count = () => (reference ? 0 : frames());
    await sleep(1000);
    const c0 = cpu(), f0 = await count(), t0 = Date.now();
    await sleep(idleSeconds * 1000);
    const c1 = cpu(), f1 = await count(), t1 = Date.now();
    return {cores: diff(c0, c1, t1 - t0), frames: f1 - f0};
  }
  // Pointer moves to x +- 20 px, each followed by one animation frame: the CPU per move. The
  // same moves first, unmeasured: V8 compiles the hot wasm functions again, optimised, in the
  // background during their first calls (10 ms a move of a first drag here), once per visit.
  async function moveCost(x, y, reference = false) {
    const counted = (f) => (reference ? 0 : f());
    for (let i = 1; i <= 40; ++i) {
      await page.mouse.move(x + (i % 40) - 20, y);
      await animationFrame();
    }
    await sleep(500);
    const c0 = cpu(), f0 = await counted(frames), b0 = await counted(builds), t0 = Date.now();
    for (let i = 1; i <= moves; ++i) {
      await page.mouse.move(x + (i % 40) - 20, y);
      await animationFrame();
    }
    const c1 = cpu(), f1 = await counted(frames), b1 = await counted(builds), t1 = Date.now();
    return {ms_per_move: diff(c0, c1, moves), frames_per_move: (f1 - f0) / moves,
            builds_per_move: (b1 - b0) / moves, wall_ms_per_move: (t1 - t0) / moves};
  }
  async function measurePage(dir, query) {
    const first_frame = await load('fresh=1' + query, dir);
    // A build from before the page drew on demand (a --baseline) draws every animation frame and
    // never settles: for it, settling is a second's wait.
    let settle = settled;
    if (dir) {
      const f0 = await frames();
      await sleep(1000);
      if ((await frames()) - f0 > 20) settle = () => sleep(1000);
    }
    await settle();
    const idle_cost = await idle();
    const l = await layout();
    // The command window's empty part: below its last line of code, clear of the help line.
    const c = l.command;
    const codeBottom = Math.max(...l.spans.filter((s) => s.rect[0] >= c[0] && s.rect[0] < c[0] + c[2])
                                        .map((s) => s.rect[1] + s.rect[3]));
    const hy = Math.min(codeBottom + 60, codeBottom + (c[1] + c[3] - codeBottom) / 2);
    const hover = await moveCost(c[0] + c[2] / 2, hy);
    await settle();
    const s = span(l, 'material.front.diffuse', 0);
    const [sx, sy] = centre(s.rect);
    await page.mouse.move(sx, sy);
    await settle();
    await page.mouse.down();
    await settle();
    const drag = await moveCost(sx, sy);
    await page.mouse.up();
    await settle();
    return {first_frame, idle: idle_cost, hover, drag};
  }
  async function measureReference(file) {
    await page.goto(`${origin}/${file}`);
    return (await idle(true)).cores.all;
  }
  async function measurePresent() {
    await page.goto(`${origin}/present.html`);
    await sleep(500);
    return (await moveCost(640, 400, true)).ms_per_move.all;
  }

  const pages = [];
  const all = flagValue('--query').map((q) => '&' + q).join('');  // every page's, the baseline's too
  if (baselineDir) pages.push({label: 'before', dir: '/baseline', query: all});
  pages.push({label: baselineDir ? 'after' : 'page', dir: '', query: all});
  for (const v of flagValue('--variant')) {
    const [label, query] = [v.slice(0, v.indexOf(':')), v.slice(v.indexOf(':') + 1)];
    pages.push({label, dir: '', query: all + '&' + query});
  }
  const results = Object.fromEntries(pages.map((p) => [p.label, []]));
  const reference = {blank: [], raf: [], present: []};
  for (let round = 0; round < rounds; ++round) {
    reference.blank.push(await measureReference('blank.html'));
    reference.raf.push(await measureReference('raf.html'));
    reference.present.push(await measurePresent());
    for (const p of pages) results[p.label].push(await measurePage(p.dir, p.query));
  }
  const median = (xs) => {
    const s = [...xs].sort((a, b) => a - b);
    return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
  };
  const rows = [
    ['idle, cores', (r) => r.idle.cores.all, 3],
    ['  of which renderer', (r) => r.idle.cores.renderer || 0, 3],
    ['  of which gpu', (r) => r.idle.cores.gpu || 0, 3],
    ['idle, frames drawn', (r) => r.idle.frames, 0],
    ['hover, ms per move', (r) => r.hover.ms_per_move.all, 1],
    ['hover, frames per move', (r) => r.hover.frames_per_move, 2],
    ['drag, ms per move', (r) => r.drag.ms_per_move.all, 1],
    ['  of which renderer', (r) => r.drag.ms_per_move.renderer || 0, 1],
    ['  of which gpu', (r) => r.drag.ms_per_move.gpu || 0, 1],
    ['    its rasteriser', (r) => r.drag.ms_per_move['gpu rasteriser'] || 0, 1],
    ['    its compositor', (r) => r.drag.ms_per_move['gpu compositor'] || 0, 1],
    ['  of which browser', (r) => r.drag.ms_per_move.browser || 0, 1],
    ['drag, frames per move', (r) => r.drag.frames_per_move, 2],
    ['drag, UI builds per move', (r) => r.drag.builds_per_move, 2],
    ['drag / hover', (r) => r.drag.ms_per_move.all / Math.max(r.hover.ms_per_move.all, 0.01), 2],
    ['first frame, ms', (r) => r.first_frame.page_ms, 0],
  ];
  const medians = {};
  let table = `page_test: measured at 1280x800, medians of ${rounds} rounds` +
              (pages.length > 1 ? ' (the pages alternate in each round)' : '') + '\n';
  table += 'page_test:   ' + ''.padEnd(24) + pages.map((p) => p.label.padStart(10)).join('') + '\n';
  for (const [name, get, digits] of rows) {
    table += 'page_test:   ' + name.padEnd(24);
    for (const p of pages) {
      const m = median(results[p.label].map(get));
      (medians[p.label] = medians[p.label] || {})[name.trim()] = m;
      table += m.toFixed(digits).padStart(10);
    }
    table += '\n';
  }
  table += `page_test:   references: a blank page idles at ${median(reference.blank).toFixed(3)} cores, ` +
           `an empty requestAnimationFrame loop at ${median(reference.raf).toFixed(3)}\n`;
  const firstHover = medians[pages[0].label]['hover, ms per move'];
  table += `page_test:   a WebGL canvas of this size presenting a frame per move (one pixel cleared): ` +
           `${median(reference.present).toFixed(1)} ms per move, ` +
           `${(median(reference.present) / Math.max(firstHover, 0.01)).toFixed(2)} times the ${pages[0].label}'s hover\n`;
  process.stdout.write(table);
  const sizes = {};
  for (const f of ['gltutor.html', 'gltutor.js', 'gltutor.wasm', 'gltutor.data'])
    sizes[f] = fs.statSync(path.join(buildDir, f)).size;
  fs.writeFileSync(path.join(out, 'measure.json'),
                   JSON.stringify({medians, runs: results, reference, sizes}, null, 1));
}

if (screenshots) {
  const dir = path.join(workDir, 'screenshots');
  fs.mkdirSync(dir, {recursive: true});
  for (const tutor of ['lightmaterial', 'lightposition'])
    for (const lecture of [0, 1]) {
      await load(`fresh=1&tutor=${tutor}&lecture=${lecture}`);
      await settled();
      await page.screenshot({path: path.join(dir, `${tutor}${lecture ? '-lecture' : ''}.png`)});
    }
  // An exercise of the built-in lesson in each compare mode, chosen with the panel's radio buttons.
  await load('fresh=1&lesson=lecture11&step=4');
  await settled();
  const modes = ['side-by-side', 'slider', 'onion', 'difference'];
  for (let m = 0; m < modes.length; ++m) {
    const r = (await layout()).lesson.items[`mode ${m}`];
    if (!r) fail(`the lesson panel drew no mode ${m}`);
    // Each of move, press and release in a frame of its own (ImGui reads the button once a frame).
    await page.mouse.move(...centre(r));
    await settled();
    await page.mouse.down();
    await settled();
    await page.mouse.up();
    await settled();
    await page.mouse.move(2, 2);  // no hover left on the panel
    await settled();
    await page.screenshot({path: path.join(dir, `lesson-compare-${modes[m]}.png`)});
  }
}

fs.writeFileSync(path.join(out, 'console.txt'), log.join('\n'));
await browser.close();
server.close();
console.log('page_test: done');
