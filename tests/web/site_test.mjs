// site_test.mjs: the web page on a course site (app/web/lesson_site.h), in Debian's headless
// Chromium, for tests/test_web_site.cpp. One browser, a few pages:
//
//   node site_test.mjs SITE_DIR WORK_DIR
//
// SITE_DIR is the course site: the page's four files and lessons/ (week3.json, broken.json,
// lecture11.json), served here from one origin; a second origin serves a lesson too, which must
// never be asked for. What the page showed goes into WORK_DIR/site.json for the C++ test, with
// the screen views of a Copy link's page and of the page it opened (link_from.png,
// link_to.png), and a screenshot of the page on the site's lesson (site_lesson.png).
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import zlib from 'node:zlib';
import puppeteer from 'puppeteer-core';

const [siteDir, workDir] = process.argv.slice(2);
const deadline = 120000;  // generous: CI's machine is busy; every wait is for an event
const types = {'.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json'};
const asked = [];  // every path the site was asked for
const serve = (root, log) => http.createServer((req, res) => {
  const url = decodeURIComponent(new URL(req.url, 'http://site').pathname);
  log.push(url);
  const file = path.join(root, path.normalize(url));
  if (!file.startsWith(root + path.sep)) {
    res.writeHead(403);
    res.end();
    return;
  }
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
const site = serve(path.resolve(siteDir), asked);
await new Promise((r) => site.listen(0, '127.0.0.1', r));
const origin = `http://127.0.0.1:${site.address().port}`;
const evilAsked = [];
const evil = serve(path.resolve(siteDir), evilAsked);
await new Promise((r) => evil.listen(0, '127.0.0.1', r));
const evilOrigin = `http://127.0.0.1:${evil.address().port}`;

const browser = await puppeteer.launch({
  executablePath: process.env.GLTUTOR_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const cdp = await browser.target().createCDPSession();
for (const name of ['clipboard-read', 'clipboard-write'])
  await cdp.send('Browser.setPermission', {permission: {name}, setting: 'granted', origin});
const log = [];
const fail = (what) => {
  fs.writeFileSync(path.join(workDir, 'site_console.txt'), log.join('\n'));
  console.error('site_test: ' + what);
  process.exit(1);
};
const newPage = async (context) => {
  const page = await (context || browser).newPage();
  await page.setViewport({width: 1024, height: 720});
  page.on('console', (m) => log.push(m.text()));
  page.on('pageerror', (e) => log.push('page error: ' + e.message));
  return page;
};

// ---- what the page says, through its test hooks ----
const layout = async (page) => JSON.parse(await page.evaluate(() => Module.ccall('gltutor_layout_json', 'string', [], [])));
const state = async (page) => JSON.parse(await page.evaluate(() => Module.ccall('gltutor_state_json', 'string', [], [])));
const frames = (page) => page.evaluate(() => Module.ccall('gltutor_frames', 'number', [], []));
async function load(page, address) {
  await page.goto(origin + '/gltutor.html' + address);
  await page.waitForFunction(() => window.Module && Module.firstFrameTime, {timeout: deadline})
      .catch(() => fail('no first frame at ' + address));
}
async function settled(page) {
  let last = await frames(page);
  const start = Date.now();
  for (;;) {
    await new Promise((r) => setTimeout(r, 300));
    const now = await frames(page);
    if (now === last) return;
    last = now;
    if (Date.now() - start > deadline) fail('the page never settles');
  }
}
// Waits until the page's layout says what `ok` wants.
async function until(page, ok, what) {
  const start = Date.now();
  for (;;) {
    const l = await layout(page);
    if (ok(l)) return l;
    if (Date.now() - start > deadline) fail('the page never showed ' + what + ': ' + JSON.stringify({status: l.status, lesson: l.lesson}));
    await new Promise((r) => setTimeout(r, 100));
  }
}
const centre = (r) => [r[0] + r[2] / 2, r[1] + r[3] / 2];
async function click(page, rect) {
  const [x, y] = centre(rect);
  await page.mouse.move(x, y);
  await settled(page);
  await page.mouse.down();
  await settled(page);
  await page.mouse.up();
  await settled(page);
}
async function dragBy(page, rect, dx) {
  const [x, y] = centre(rect);
  await page.mouse.move(x, y);
  await settled(page);
  await page.mouse.down();
  await settled(page);
  for (let i = 1; i <= 4; ++i) {
    await page.mouse.move(x + (dx * i) / 4, y);
    await settled(page);
  }
  await page.mouse.up();
  await settled(page);
}
// Clicks a widget of the lesson panel once a frame has drawn it.
async function clickItem(page, name) {
  const l = await until(page, (x) => x.lesson && x.lesson.items[name], 'the lesson panel\'s ' + name);
  await click(page, l.lesson.items[name]);
}
const span = (l, p, c) => l.spans.find((s) => s.path === p && s.component === c);
// The progress the page keeps for a lesson (its key: the path and title).
const kept = (page) => page.evaluate(() => {
  const out = {};
  for (let i = 0; i < localStorage.length; ++i) {
    const k = localStorage.key(i);
    if (k.startsWith('gltutor-lesson-progress:')) out[k] = JSON.parse(localStorage.getItem(k)).lesson;
  }
  return out;
});
// Waits until the kept progress of `source` says what `ok` wants (it is written a moment after a change).
async function keptUntil(page, source, ok, what) {
  const start = Date.now();
  for (;;) {
    const k = Object.values(await kept(page)).find((p) => p.source === source);
    if (k && ok(k)) return k;
    if (Date.now() - start > deadline) fail('the browser never kept ' + what + ': ' + JSON.stringify(k));
    await new Promise((r) => setTimeout(r, 100));
  }
}
async function saveScreen(page, name) {
  const file = `/test-${name}.png`;
  await page.evaluate((f) => Module.ccall('gltutor_save_png', null, ['string', 'number'], [f, 0]), file);
  await page.waitForFunction((f) => {
    try { return Module.FS.stat(f).size > 0; } catch (e) { return false; }
  }, {timeout: deadline}, file).catch(() => fail('no PNG of ' + name));
  fs.writeFileSync(path.join(workDir, name + '.png'), Buffer.from(await page.evaluate((f) => Array.from(Module.FS.readFile(f)), file)));
}
const result = {};
const t0 = Date.now();
const lap = (what) => { (result.ms ||= {})[what] = Date.now() - t0; };
// States compared as values: the page prints them in the table's order, the kept progress in another.
const canon = (v) => Array.isArray(v) ? v.map(canon)
    : v && typeof v === 'object' ? Object.fromEntries(Object.keys(v).sort().map((k) => [k, canon(v[k])])) : v;
const same = (a, b) => JSON.stringify(canon(a)) === JSON.stringify(canon(b));
const b64url = (buf) => buf.toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
const link = (text) => b64url(zlib.deflateRawSync(Buffer.from(text)));

// ---- the site's lesson: opened, a step and a number changed, reloaded, reset ----
const page = await newPage();
await load(page, '?lesson=week3');
let l = await until(page, (x) => x.lesson && x.lesson.source === 'lessons/week3.json', 'the site\'s lesson');
result.opened = {title: l.lesson.lesson_title, step: l.lesson.step, steps: l.lesson.steps, status: l.status,
                 status_is_error: l.status_is_error};
await settled(page);
await page.mouse.move(5, 5);
await settled(page);
await page.screenshot({path: path.join(workDir, 'site_lesson.png')});

for (let guard = 0; l.lesson.step < 3; ++guard) {  // Next > to step 3, as a student clicks
  if (guard > 4) fail('Next never reached step 3');
  await clickItem(page, 'next');
  l = await layout(page);
}
const diffuse = span(l, 'material.front.diffuse', 0);
if (!diffuse) fail('no material.front.diffuse on step 3');
await dragBy(page, diffuse.rect, 40);
l = await layout(page);
const changed = {step: l.lesson.step, diffuse: span(l, 'material.front.diffuse', 0).text, state: await state(page)};
result.changed = {step: changed.step, diffuse_before: diffuse.text, diffuse_after: changed.diffuse};
await keptUntil(page, 'lessons/week3.json', (p) => p.step === 3 && same(p.states.find((s) => s.step === 3)?.state, changed.state),
                'step 3 with the changed number');
await load(page, '?lesson=week3');  // a reload: the address as the student left it
l = await until(page, (x) => x.lesson && x.lesson.source === 'lessons/week3.json', 'the site\'s lesson after a reload');
result.reloaded = {step: l.lesson.step, diffuse: span(l, 'material.front.diffuse', 0)?.text, status: l.status,
                   same_state: same(await state(page), changed.state)};

lap('reloaded');
// ---- Copy link: step 3 with the changed number, opened in a fresh browser profile ----
await settled(page);
await page.evaluate(() => { Module.lastLink = undefined; Module.ccall('gltutor_copy_link', null, [], []); });
await page.waitForFunction(() => Module.lastLink, {timeout: deadline}).catch(() => fail('Copy link made no link'));
const url = await page.evaluate(() => Module.lastLink);
l = await until(page, (x) => x.status.startsWith('Copied a link'), 'Copy link\'s note');
result.copied = {url, clipboard: await page.evaluate(() => navigator.clipboard.readText()), status: l.status};
await settled(page);
await saveScreen(page, 'link_from');
lap('copied');
const fresh = await browser.createBrowserContext();
const other = await newPage(fresh);
await other.goto(url);
await other.waitForFunction(() => window.Module && Module.firstFrameTime, {timeout: deadline}).catch(() => fail('no first frame from the link'));
let o = await until(other, (x) => x.lesson && x.lesson.step === 3 && !x.status.startsWith('Opening'), 'the link\'s step');
result.link_opened = {step: o.lesson.step, source: o.lesson.source, status: o.status, status_is_error: o.status_is_error,
                      same_state: same(await state(other), changed.state),
                      address_after: await other.evaluate(() => location.href)};
await settled(other);
await saveScreen(other, 'link_to');
await other.close();

// ---- Reset progress: the panel asks, then the lesson starts over ----
await clickItem(page, 'reset progress');
await clickItem(page, 'start over');
l = await until(page, (x) => x.lesson.step === 1, 'step 1 after Reset progress');
const reset = await keptUntil(page, 'lessons/week3.json', (p) => p.step === 1 && !p.states.some((s) => s.step === 3),
                              'the reset progress');
result.reset = {step: l.lesson.step, passed: l.lesson.steps_passed, kept_step: reset.step,
                kept_states: reset.states.map((s) => s.step)};
lap('link_opened');
// ---- refused: another site, above the folder, a broken lesson, hostile links ----
// Each in a fresh profile, which starts from the defaults and must keep them (the C++ test
// compares the state); a lesson refused and a link refused share a page.
const bomb = link(' '.repeat(20 << 20));  // 20 MB of spaces, a few kilobytes deflated
const cases = [
  {name: 'another_site', address: `?lesson=${encodeURIComponent(evilOrigin + '/lessons/week3.json')}#s=!!!`},
  {name: 'other_host', address: '?lesson=//evil.example/x#s=' + link('{"material": {')},
  {name: 'above', address: '?lesson=lessons/%2e%2e/%2E%2e/outside.json#s=' + bomb},
  {name: 'broken', address: '?lesson=broken#s=' + link('{"material": {"front": {"shininess": 500}}}')},
];
result.refused = {};
const strangers = await browser.createBrowserContext();
for (const c of cases) {
  const p = await newPage(strangers);
  await p.goto(origin + '/gltutor.html' + c.address);
  await p.waitForFunction(() => window.Module && Module.firstFrameTime, {timeout: deadline}).catch(() => fail('no first frame: ' + c.name));
  const x = await until(p, (y) => y.status && !y.status.startsWith('Opening'), 'a refusal: ' + c.name);
  result.refused[c.name] = {status: x.status, status_is_error: x.status_is_error, lesson: x.lesson || null,
                            state: await state(p), address_after: await p.evaluate(() => location.href)};
  await p.close();
}
lap('refused');
result.refused.site_asked = asked.filter((a) => a.includes('outside'));
result.refused.other_origin_asked = evilAsked;

// ---- a full storage and a closed clipboard: messages, and the lesson goes on ----
{
  const p = await newPage(await browser.createBrowserContext());
  await p.evaluateOnNewDocument(() => {
    Storage.prototype.setItem = function() { throw new DOMException('the quota is used up', 'QuotaExceededError'); };
    Object.defineProperty(navigator, 'clipboard', {value: {writeText: () => Promise.reject(new Error('denied'))}});
  });
  await load(p, '?lesson=week3');
  // Opening the lesson is progress to keep: the browser refuses it, and the page says so.
  let x = await until(p, (y) => y.lesson && y.status.includes('did not keep'), 'the full storage\'s message');
  result.full_storage = {status: x.status, status_is_error: x.status_is_error, step: x.lesson.step};
  await settled(p);
  await clickItem(p, 'next');
  x = await until(p, (y) => y.lesson.step === 2, 'step 2 with a full storage');
  result.full_storage.next_step = x.lesson.step;
  await p.evaluate(() => Module.ccall('gltutor_copy_link', null, [], []));
  await p.waitForFunction(() => Module.lastLink, {timeout: deadline}).catch(() => fail('no link without a clipboard'));
  x = await until(p, (y) => y.status.includes('clipboard'), 'the note without a clipboard');
  result.no_clipboard = {status: x.status, shown: await p.evaluate(() => {
    const i = document.querySelector('#gltutor-link input');
    return i ? {value: i.value, selected: i.selectionEnd - i.selectionStart} : null;
  }), link: await p.evaluate(() => Module.lastLink)};
  await p.close();
}
lap('full_storage');
await fresh.close();
await strangers.close();

fs.writeFileSync(path.join(workDir, 'site.json'), JSON.stringify(result, null, 1));
fs.writeFileSync(path.join(workDir, 'site_console.txt'), log.join('\n'));
await browser.close();
site.close();
evil.close();
