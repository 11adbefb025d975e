// Loads a CZML document with CesiumJS's own reader (CzmlDataSource, in Node: no rendering) and
// checks what a Cesium viewer would get: every packet but the document is an entity, the clock
// spans the mission, the satellite's INERTIAL position and body orientation at each of its
// sample times are the file's samples, and every route and swath entity has its graphics.
//   node czml_load.mjs FILE.czml
// Exit 0 and "ok: ..." or exit 1 with the reason.
// CzmlDataSource tests `instanceof Image` etc. on material values: Node has no DOM.
for (const name of ["Image", "HTMLImageElement", "HTMLCanvasElement", "HTMLVideoElement"])
  globalThis[name] ??= class {};
const Cesium = await import("cesium");
import fs from "node:fs";

function fail(why) {
  console.log("FAILED:", why);
  process.exit(1);
}

const text = fs.readFileSync(process.argv[2], "utf8");
const packets = JSON.parse(text);
const ds = await Cesium.CzmlDataSource.load(packets);
const entities = ds.entities.values;
if (entities.length !== packets.length - 1)
  fail(`${entities.length} entities from ${packets.length - 1} packets`);
const doc = packets[0];
const [begin, end] = doc.clock.interval.split("/").map((s) => Cesium.JulianDate.fromIso8601(s));
if (!Cesium.JulianDate.equalsEpsilon(ds.clock.startTime, begin, 1e-6) ||
    !Cesium.JulianDate.equalsEpsilon(ds.clock.stopTime, end, 1e-6))
  fail("the clock is not the document's interval");

const satPacket = packets.find((p) => p.id === "satellite");
const sat = ds.entities.getById("satellite");
const epoch = Cesium.JulianDate.fromIso8601(satPacket.position.epoch);
const c = satPacket.position.cartesian;
let worstR = 0;
for (let i = 0; i < c.length; i += 4) {
  const t = Cesium.JulianDate.addSeconds(epoch, c[i], new Cesium.JulianDate());
  const p = sat.position.getValueInReferenceFrame(t, Cesium.ReferenceFrame.INERTIAL, new Cesium.Cartesian3());
  if (!p) fail(`no inertial position at sample ${i / 4}`);
  worstR = Math.max(worstR, Cesium.Cartesian3.distance(p, new Cesium.Cartesian3(c[i + 1], c[i + 2], c[i + 3])));
}
if (worstR > 1e-3) fail(`Cesium's inertial positions differ from the samples by ${worstR} m`);
const o = satPacket.orientation.unitQuaternion;
let worstQ = 0;
for (let i = 0; i < o.length; i += 5) {
  const t = Cesium.JulianDate.addSeconds(epoch, o[i], new Cesium.JulianDate());
  const q = sat.orientation.getValue(t);
  if (!q) fail(`no orientation at sample ${i / 5}`);
  // [X, Y, Z, W] as CZML specifies: Cesium's Quaternion(x, y, z, w).
  const want = new Cesium.Quaternion(o[i + 1], o[i + 2], o[i + 3], o[i + 4]);
  const d = Math.min(Math.hypot(q.x - want.x, q.y - want.y, q.z - want.z, q.w - want.w),
                     Math.hypot(q.x + want.x, q.y + want.y, q.z + want.z, q.w + want.w));
  worstQ = Math.max(worstQ, d);
}
if (worstQ > 1e-9) fail(`Cesium's orientation differs from the samples by ${worstQ}`);
const mid = Cesium.JulianDate.addSeconds(begin, 0.5 * Cesium.JulianDate.secondsDifference(end, begin), new Cesium.JulianDate());
if (!sat.position.getValue(mid) || !sat.orientation.getValue(mid)) fail("no state at the mission's middle");
let routes = 0, swaths = 0;
for (const e of entities) {
  if (e.id.startsWith("route_") && !e.id.includes("_swath_")) {
    if (!e.polyline || e.polyline.positions.getValue(begin).length < 2) fail(`${e.id}: no polyline`);
    ++routes;
  } else if (e.id.includes("_swath_")) {
    const h = e.polygon && e.polygon.hierarchy.getValue(end);
    if (!h || h.positions.length < 4) fail(`${e.id}: no polygon`);
    if (!e.parent) fail(`${e.id}: no parent route`);
    ++swaths;
  }
}
if (routes === 0 || swaths === 0) fail(`${routes} routes, ${swaths} swaths`);
console.log(`ok: Cesium ${Cesium.VERSION} read ${entities.length} entities; positions = samples to ` +
            `${worstR.toExponential(2)} m (${c.length / 4}), orientations to ${worstQ.toExponential(2)} ` +
            `(${o.length / 5}); ${routes} routes, ${swaths} swath polygons`);
process.exit(0);
