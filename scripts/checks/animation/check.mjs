// The animation check's two parts (run by scripts/checks/animation.sh):
//   node check.mjs validate DIR...      every .glb under the folders passes
//                                       the Khronos glTF validator with 0
//                                       errors and 0 warnings
//   node check.mjs page HTML CSV KIND [SHOTS]
//                                       the page opens offline in headless
//                                       Chromium, reports its animation and
//                                       duration, and at chosen times the
//                                       tracked magenta marker is where the
//                                       run's table puts it, projected with
//                                       the page's camera (within 3 pixels);
//                                       SHOTS: a folder for screenshots
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const require = createRequire(import.meta.url);

function fail(message) {
  console.error(`animation check: ${message}`);
  process.exit(1);
}

function glbFiles(dir) {
  if (!fs.existsSync(dir)) return [];
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) return glbFiles(p);
    return e.name.endsWith('.glb') ? [p] : [];
  });
}

async function validate(dirs) {
  const validator = require('gltf-validator');
  const files = dirs.flatMap(glbFiles);
  if (files.length === 0) fail(`no .glb files under ${dirs.join(', ')}`);
  for (const f of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(f)), {
      uri: path.basename(f),
      maxIssues: 100,
    });
    const { numErrors, numWarnings, messages } = report.issues;
    if (numErrors !== 0 || numWarnings !== 0) {
      const shown = messages
        .filter((m) => m.severity <= 1)
        .map((m) => `  ${m.code} ${m.pointer || ''}: ${m.message}`)
        .join('\n');
      fail(`${f}: ${numErrors} errors, ${numWarnings} warnings\n${shown}`);
    }
  }
  console.log(`${files.length} .glb files: 0 errors, 0 warnings (glTF validator ${validator.version()})`);
}

function csv(file) {
  const [head, ...rows] = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = head.split(',');
  const values = rows.map((r) => r.split(',').map(Number));
  return { column: (n) => {
    const k = names.indexOf(n);
    if (k < 0) fail(`${file} has no column ${n}`);
    return values.map((r) => r[k]);
  } };
}

// Where the tracked marker is at each row, from the table alone.
function tracked(kind, table) {
  const t = table.column('time_s');
  if (kind === 'slider-crank') {
    // The crank pin: 50 mm from the pivot at the crank angle.
    const angle = table.column('crank_in_plane.rotation_rad');
    return t.map((time, k) => ({ time, point: [0.05 * Math.cos(angle[k]), 0.05 * Math.sin(angle[k]), 0] }));
  }
  if (kind === 'expander') {
    // Piston 1's ball centre: on its cylinder's axis at theta = 90 deg,
    // y_cyl = R (1 + cos alpha) / 2 for the default R = 58.5 mm and
    // alpha = 20 deg, at the table's height.
    const yCyl = 0.5 * 0.0585 * (1 + Math.cos((20 * Math.PI) / 180));
    const z = table.column('piston1.position_world_z_m');
    return t.map((time, k) => ({ time, point: [0, yCyl, z[k]] }));
  }
  if (kind === 'expander-free') {
    // A free run's table has the shaft angle only: piston 1's height from
    // the closed-form kinematics for the default geometry (R = 58.5 mm,
    // alpha = 20 deg, l = 0.2 m, theta_1 = 90 deg, the eq. 2 cylinder
    // radius): z = R sin(alpha) cos(phi) + sqrt(l^2 - d^2), with the rod
    // offset d = R (1 - cos alpha) / 2.
    const [R, alpha, l] = [0.0585, (20 * Math.PI) / 180, 0.2];
    const yCyl = 0.5 * R * (1 + Math.cos(alpha));
    const d = 0.5 * R * (1 - Math.cos(alpha));
    const phi = table.column('phi_deg').map((x) => (x * Math.PI) / 180);
    return t.map((time, k) => ({
      time,
      point: [0, yCyl, R * Math.sin(alpha) * Math.cos(phi[k]) + Math.sqrt(l * l - d * d)],
    }));
  }
  fail(`unknown kind ${kind}`);
}

async function page(html, csvFile, kind, shots) {
  const { chromium } = require('playwright-core');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'animation-check-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1000, height: 760 },
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--enable-unsafe-swiftshader',
    ],
  });
  try {
    await context.setOffline(true);
    const requests = [];
    await context.route('**/*', (route) => {
      const url = route.request().url();
      if (url.startsWith('file:')) return route.continue();
      requests.push(url);
      return route.abort();
    });
    const p = context.pages()[0] || (await context.newPage());
    const errors = [];
    p.on('pageerror', (e) => errors.push(String(e)));
    await p.goto(`file://${path.resolve(html)}`);
    const info = await p.evaluate(async () => {
      const v = await window.viewer;
      v.pause();
      return { clip: v.clip, duration: v.duration, nodes: v.nodes };
    });
    if (errors.length) fail(`${html}: ${errors.join('; ')}`);
    if (requests.length) fail(`${html} asked the network for ${requests.join(', ')}`);
    if (!info.clip || !(info.duration > 0)) fail(`${html}: no animation (${JSON.stringify(info)})`);
    const rows = tracked(kind, csv(csvFile));
    const last = rows[rows.length - 1].time;
    if (info.duration + 1e-9 < last) fail(`${html}: duration ${info.duration} s before the table's last time ${last} s`);
    const picks = [0, 0.23, 0.5, 0.77].map((f) => rows[Math.round(f * (rows.length - 1))]);
    let worst = 0;
    for (const [k, row] of picks.entries()) {
      const found = await p.evaluate(async ({ time, point }) => {
        const v = await window.viewer;
        v.setTime(time);
        const canvas = document.querySelector('#view canvas');
        const copy = document.createElement('canvas');
        copy.width = canvas.width;
        copy.height = canvas.height;
        const pen = copy.getContext('2d');
        pen.drawImage(canvas, 0, 0);
        const { data, width, height } = pen.getImageData(0, 0, copy.width, copy.height);
        let sx = 0;
        let sy = 0;
        let n = 0;
        for (let y = 0; y < height; y++) {
          for (let x = 0; x < width; x++) {
            const i = 4 * (y * width + x);
            const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
            if (r > 170 && b > 170 && g < 170 && r - g > 60 && b - g > 60) {
              sx += x + 0.5;
              sy += y + 0.5;
              n++;
            }
          }
        }
        const box = canvas.getBoundingClientRect();
        const expected = v.project(point);
        return { n, centroid: [box.left + sx / n, box.top + sy / n], expected };
      }, row);
      if (found.n < 20) fail(`${html}: the tracked marker is not in sight at t = ${row.time} s (${found.n} pixels)`);
      const d = Math.hypot(found.centroid[0] - found.expected[0], found.centroid[1] - found.expected[1]);
      worst = Math.max(worst, d);
      if (d > 3) {
        fail(`${html}: at t = ${row.time} s the marker is at ${found.centroid.map((x) => x.toFixed(1))} px, the table puts it at ${found.expected.map((x) => x.toFixed(1))} px (${d.toFixed(1)} px apart)`);
      }
      if (shots) {
        fs.mkdirSync(shots, { recursive: true });
        await p.screenshot({ path: path.join(shots, `${kind}_${k}.png`) });
      }
    }
    console.log(`${html}: animation "${info.clip}", ${info.duration.toPrecision(6)} s, ${info.nodes.length} nodes; tracked marker within ${worst.toFixed(2)} px of the table at ${picks.length} times`);
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
}

const [command, ...args] = process.argv.slice(2);
if (command === 'validate') await validate(args);
else if (command === 'page') await page(...args);
else fail('usage: check.mjs validate DIR... | page HTML CSV KIND [SHOTS]');
