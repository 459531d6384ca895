// The module reads a scene's numbers exactly as JavaScript's JSON.parse does (the oracle: the engine's correctly
// rounded parser, ECMAScript's number grammar): in WebAssembly the JSON lexer's strtod is the engine's parser
// (wasm_bindings/number_reading.cpp), and these cases check the text it is handed (sign, fraction, exponent, long
// mantissas, halfway cases, subnormals) and what it hands back. The values go in as a chain's link offsets, as text,
// and come back through toJSON (17 significant digits, which identify a double).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadIkplay } from 'ikplay';
import { seededRandom } from './fixtures.mjs';

const ik = await loadIkplay();

/** A chain scene's text with one link per number, the number as the x of the link's origin, written as given. */
function chainText(numbers) {
  const links = numbers.map(
    (text, i) =>
      `{"name":"l${i}","parent":${i ? `"l${i - 1}"` : 'null'},"origin":{"xyz":[${text},0,0]},` +
      `"joint":{"type":"revolute","axis":[0,0,1]}}`,
  );
  return `{"format":"ikplay-scene","version":1,"links":[${links.join(',')}],"effectors":[{"name":"e","link":"l${numbers.length - 1}"}]}`;
}

function readBack(numbers) {
  const scene = ik.loadScene(chainText(numbers));
  try {
    return scene.toJSON().links.map((link) => link.origin.xyz[0]);
  } finally {
    scene.dispose();
  }
}

test('hard cases read as JSON.parse reads them', () => {
  const numbers = [
    '0.1',
    '0.30000000000000004',
    '-0.0',
    '1E5',
    '1e+2',
    '12.5e-1',
    '-7.25E-3',
    '1e-320', // subnormal
    '4.9e-324', // the smallest subnormal
    '2.4703282292062327e-324', // just under half of it: 0
    '2.4703282292062328e-324', // just over: the smallest subnormal
    '2.2250738585072011e-308', // the largest subnormal's neighbour (a historic strtod hang)
    '0.1000000000000000055511151231257827021181583404541015625', // 0.1's exact value
    '1.00000000000000011102230246251565404236316680908203125', // halfway between 1 and the next double: even, 1
    '1.00000000000000011102230246251565404236316680908203126', // just over halfway: the next double
    '999999999.99999999999999999',
    '123456789012345678901234567890e-22',
    `0.${'0'.repeat(300)}1`,
    `3.${'1'.repeat(800)}`,
  ];
  const got = readBack(numbers);
  numbers.forEach((text, i) => assert.ok(Object.is(got[i], JSON.parse(text)), `${text}: read ${got[i]}`));
});

test('2,000 random numbers in several spellings read as JSON.parse reads them', () => {
  const random = seededRandom(20261222);
  const numbers = [];
  for (let i = 0; i < 2000; i++) {
    const value = (random() - 0.5) * 10 ** Math.floor(random() * 24 - 15);
    const digits = 1 + Math.floor(random() * 21);
    const spellings = [value.toPrecision(digits), value.toExponential(digits - 1), String(value)];
    numbers.push(spellings[i % 3].replace('e+', i % 2 ? 'E+' : 'e'));
  }
  const got = readBack(numbers);
  numbers.forEach((text, i) => assert.ok(Object.is(got[i], JSON.parse(text)), `${text}: read ${got[i]}`));
});

test('a number too large to be a double is refused with its field named, and the module stays usable', () => {
  assert.throws(() => ik.loadScene(chainText(['0.5', '1e400'])), {
    message: 'links[1].origin.xyz[0]: must be finite and at most 1e9 in magnitude',
  });
  assert.deepEqual(readBack(['0.5', '-2.5e-3']), [0.5, -0.0025]);
});
