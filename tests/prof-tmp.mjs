import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS } from './browser/chromium-args.ts';
const b = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const url = process.argv[2];
const ctx = await b.newContext({ viewport: { width: 1280, height: 900 } });
const page = await ctx.newPage();
const cdp = await ctx.newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
await cdp.send('Profiler.start');
await page.goto(url, { waitUntil: 'load' });
await page.waitForSelector('html[data-ready="true"]');
const { profile } = await cdp.send('Profiler.stop');
const self = {}; const byId = new Map(profile.nodes.map(n => [n.id, n]));
const dt = profile.timeDeltas; const counts = {};
for (let i = 0; i < profile.samples.length; i++) counts[profile.samples[i]] = (counts[profile.samples[i]] || 0) + (dt[i] || 0);
// inclusive time per function: walk parents
const parent = new Map(); for (const n of profile.nodes) for (const c of n.children || []) parent.set(c, n.id);
const incl = {};
for (const [id, t] of Object.entries(counts)) {
  const seen = new Set(); let cur = Number(id);
  while (cur !== undefined) { const n = byId.get(cur); const k = `${n.callFrame.functionName || '(anon)'} ${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`; if (!seen.has(k)) { incl[k] = (incl[k] || 0) + t; seen.add(k); } cur = parent.get(cur); }
  const n = byId.get(Number(id)); const k = `${n.callFrame.functionName || '(anon)'} ${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`; self[k] = (self[k] || 0) + t;
}
const top = (o) => Object.entries(o).sort((a,b)=>b[1]-a[1]).slice(0,22).map(([k,v])=>`${(v/1000).toFixed(0).padStart(6)} ${k}`).join('\n');
console.log('INCLUSIVE\n' + top(incl)); console.log('SELF\n' + top(self));
await b.close();
