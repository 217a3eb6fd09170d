// The three.js peer of bench_motion: BVHLoader.parse(text) on BVH files read into memory first,
// timed the way bench_motion times parseBvh (one calibration parse, then a batch lasting at least
// --min-seconds; --big-bvh files once, with no calibration, after the others have warmed the JIT).
// Prints one JSON object per file on stdout, in bench_motion's format.
//   node threejs_bvh_bench.mjs [--round N] [--min-seconds S] [--bvh FILE]... [--big-bvh FILE]...
import { readFileSync } from 'node:fs';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { REVISION } from 'three';

const threeVersion = `0.${REVISION}`;

function parseArgs(argv) {
  const options = { round: 0, minSeconds: 0.2, bvhFiles: [], bigBvhFiles: [] };
  for (let i = 0; i < argv.length; i += 2) {
    const [flag, value] = [argv[i], argv[i + 1]];
    if (value === undefined) throw new Error(`missing value after ${flag}`);
    if (flag === '--round') options.round = Number(value);
    else if (flag === '--min-seconds') options.minSeconds = Number(value);
    else if (flag === '--bvh') options.bvhFiles.push(value);
    else if (flag === '--big-bvh') options.bigBvhFiles.push(value);
    else throw new Error(`unknown option ${flag}`);
  }
  return options;
}

const secondsNow = () => Number(process.hrtime.bigint()) / 1e9;

// Keeps results observable, as gSink does in bench_motion.
let sink = 0;

// Wall time per call, and the process's CPU time per call (all threads: V8's GC helpers too).
function timeBatch(minSeconds, call) {
  let iterations = 1;
  if (minSeconds > 0) {
    const start = secondsNow();
    call();
    iterations = Math.max(1, Math.ceil(minSeconds / Math.max(secondsNow() - start, 1e-9)));
  }
  const cpuStart = process.cpuUsage();
  const start = secondsNow();
  for (let i = 0; i < iterations; ++i) call();
  const wall = secondsNow() - start;
  const cpu = process.cpuUsage(cpuStart);
  return { iterations, secondsPerIteration: wall / iterations,
           cpuSecondsPerIteration: (cpu.user + cpu.system) / 1e6 / iterations };
}

const options = parseArgs(process.argv.slice(2));
const loader = new BVHLoader();
let failed = false;
const runs = [
  ...options.bvhFiles.map((file) => ({ file, kind: 'bvh_parse', minSeconds: options.minSeconds })),
  ...options.bigBvhFiles.map((file) => ({ file, kind: 'bvh_parse_big', minSeconds: 0 })),
];
for (const { file, kind, minSeconds } of runs) {
  const base = { impl: 'threejs', version: threeVersion, round: options.round, kind, file };
  const bytes = readFileSync(file);
  const text = bytes.toString('utf8');
  try {
    const t = timeBatch(minSeconds, () => {
      const result = loader.parse(text);
      sink += result.clip.tracks.length + result.skeleton.bones.length;
    });
    console.log(JSON.stringify({ ...base, bytes: bytes.length, iterations: t.iterations,
                                 seconds: t.secondsPerIteration,
                                 cpu_seconds: t.cpuSecondsPerIteration }));
  } catch (e) {
    failed = true;
    console.log(JSON.stringify({ ...base, error: String(e && e.message ? e.message : e) }));
  }
}
if (sink < 0) console.error(sink);
process.exit(failed ? 1 : 0);
