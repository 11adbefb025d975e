#!/usr/bin/env python3
"""Independent read-back of vizir-cli's outputs: Python's standard library
only, none of the project's readers. Each check reads the file as a user's tool would, checks
the names of doc/formats.md and recomputes values by a route of its own:

  guidance CSV SCENARIO   columns; unit quaternions; v = d r/dt and w_cam_eci from the
                          quaternions by central differences; the target is where the
                          boresight (+Z of q_cam_from_ecef) meets the WGS-84 ellipsoid
  represent FIT CSV       the MRP polynomials of fit.json, evaluated here, against the
                          guidance's q_cam_from_eci (its error stays under the reported one)
  imv-map ALIGN OPTIMAL   columns, the grid, the alignment law's zero longitudinal residual,
                          the optimal law no worse than alignment at every valid point
  summary SIM JSON        doc/formats.md §4.4's keys, and maxima equal to the CSV's own columns
  oem OEM CSV / aem AEM CSV  KVN structure (ODM/ADM keywords, blocks, epochs in order inside
                          START/STOP_TIME), and the states/attitudes equal the CSV's rows
  replay CSV              columns, time_utc against t_s, unit quaternions, v = d r/dt
  czml CZML OEM CSV SCENARIO  CZML structure (document packet and clock first, INERTIAL
                          positions, unitQuaternion [X, Y, Z, W] samples); the positions equal
                          the OEM's; the orientation takes the body's boresight (through the
                          scenario's mount) to the guidance's ECEF boresight; each route's
                          polyline is its guidance targets
  report DIR CSV          report.html: the routes' table (one row a route, verdicts), every
                          picture it shows beside it and a PNG, the guidance smear column =
                          the max of guidance.csv's smear_max_px on the route's rows, the Monte
                          Carlo table; report.pdf a PDF of several pages
  kml KML CZML            KML 2.2 structure (namespaces, closed rings, coordinates in range,
                          TimeSpans in order), the same routes and swaths as the CZML

Exit 0 and "ok: ..." or exit 1 with the reason."""
import csv
import datetime
import json
import math
import sys

GUIDANCE_COLUMNS = (
    "t_s route r_ecef_x_m r_ecef_y_m r_ecef_z_m v_ecef_x_m_s v_ecef_y_m_s v_ecef_z_m_s "
    "q_cam_from_ecef_w q_cam_from_ecef_x q_cam_from_ecef_y q_cam_from_ecef_z "
    "q_cam_from_eci_w q_cam_from_eci_x q_cam_from_eci_y q_cam_from_eci_z "
    "w_cam_eci_x_rad_s w_cam_eci_y_rad_s w_cam_eci_z_rad_s "
    "eps_cam_eci_x_rad_s2 eps_cam_eci_y_rad_s2 eps_cam_eci_z_rad_s2 "
    "target_lat_deg target_lon_deg target_h_m").split()
SIM_EXTRA = ["torque_x_N_m", "dist_x_N_m", "pointing_error_m", "imv_long_error_mm_s", "imv_trans_error_mm_s"]
SUMMARY_KEYS = ["max_pointing_error_m", "max_imv_long_error_mm_s", "max_imv_trans_error_mm_s",
                "max_attitude_error_arcsec", "bound_attitude_error_arcsec", "max_rate_error_deg_s",
                "bound_rate_error_deg_s", "saturated_fraction", "max_curvature_1_m", "curvature_limit_1_m"]
REPLAY_COLUMNS = ("t_s time_utc r_eci_x_m r_eci_y_m r_eci_z_m v_eci_x_m_s v_eci_y_m_s v_eci_z_m_s "
                  "q_body_from_eci_w q_body_from_eci_x q_body_from_eci_y q_body_from_eci_z "
                  "w_body_eci_x_rad_s w_body_eci_y_rad_s w_body_eci_z_rad_s gap").split()
WGS84_A, WGS84_F = 6378137.0, 1.0 / 298.257223563


class Fail(Exception):
    pass


def need(cond, what):
    if not cond:
        raise Fail(what)


def read_csv(path, required):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    need(len(rows) > 1, f"{path}: no data rows")
    header = rows[0]
    missing = [c for c in required if c not in header]
    need(not missing, f"{path}: missing columns {missing}")
    need(header[:len(required)] == required or required is SIM_EXTRA or required is REPLAY_COLUMNS,
         f"{path}: the contract's columns are not first and in order: {header[:len(required)]}")
    out = []
    for n, r in enumerate(rows[1:], start=2):
        need(len(r) == len(header), f"{path}:{n}: {len(r)} fields for {len(header)} columns")
        out.append(dict(zip(header, r)))
    return header, out


def num(row, key):
    return float(row[key])


def vec(row, prefix, suffix, names="xyz"):
    return [float(row[f"{prefix}_{c}{suffix}"]) for c in names]


def quat(row, prefix):
    return [float(row[f"{prefix}_{c}"]) for c in "wxyz"]


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw]


def qconj(q):
    return [q[0], -q[1], -q[2], -q[3]]


def rotate(q, v):  # q v q*
    return qmul(qmul(q, [0.0] + list(v)), qconj(q))[1:]


def derivative(ta, t, tb, fa, f, fb):
    """d f/dt at t from three samples at ta < t < tb (second order for unequal steps too)."""
    h1, h2 = t - ta, tb - t
    return [(h1 * h1 * y2 - h2 * h2 * y0 + (h2 * h2 - h1 * h1) * y1) / (h1 * h2 * (h1 + h2))
            for y0, y1, y2 in zip(fa, f, fb)]


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def angle_between(a, b):
    """Rotation angle between two attitudes (atan2: acos loses 1e-8 rad near 1)."""
    d = qmul(qconj(a), b)
    return 2.0 * math.atan2(norm(d[1:]), abs(d[0]))


def geodetic(p):
    """Latitude, longitude (deg) and height of an ECEF point on WGS-84 (Bowring's iteration)."""
    a, f = WGS84_A, WGS84_F
    e2 = f * (2 - f)
    x, y, z = p
    lon = math.atan2(y, x)
    s = math.hypot(x, y)
    lat = math.atan2(z, s * (1 - e2))
    for _ in range(10):
        n = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
        h = s / math.cos(lat) - n
        lat = math.atan2(z, s * (1 - e2 * n / (n + h)))
    n = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
    return math.degrees(lat), math.degrees(lon), s / math.cos(lat) - n


def ray_ellipsoid(r, d, h):
    """First intersection of r + s d (s > 0) with the ellipsoid of semi-axes a + h, b + h."""
    a = WGS84_A + h
    b = WGS84_A * (1 - WGS84_F) + h
    A = (d[0] ** 2 + d[1] ** 2) / a ** 2 + d[2] ** 2 / b ** 2
    B = 2 * ((r[0] * d[0] + r[1] * d[1]) / a ** 2 + r[2] * d[2] / b ** 2)
    C = (r[0] ** 2 + r[1] ** 2) / a ** 2 + r[2] ** 2 / b ** 2 - 1
    disc = B * B - 4 * A * C
    if disc < 0:
        return None
    s = (-B - math.sqrt(disc)) / (2 * A)
    return [r[i] + s * d[i] for i in range(3)]


def check_guidance(path, scenario):
    header, rows = read_csv(path, GUIDANCE_COLUMNS)
    with open(scenario) as f:
        need(json.load(f).get("ellipsoid", "wgs84") == "wgs84", "this check knows WGS-84 only")
    worst = {"q": 0.0, "v": 0.0, "w": 0.0, "target": 0.0}
    targets = 0
    for i, row in enumerate(rows):
        for p in ("q_cam_from_ecef", "q_cam_from_eci"):
            worst["q"] = max(worst["q"], abs(norm(quat(row, p)) - 1.0))
        # The boresight meets the ground at the target (route rows, where a target is given).
        if row["route"] != "-1" and row["target_lat_deg"] != "":
            h = num(row, "target_h_m")
            d = rotate(qconj(quat(row, "q_cam_from_ecef")), [0.0, 0.0, 1.0])
            g = ray_ellipsoid(vec(row, "r_ecef", "_m"), d, h)
            need(g is not None, f"{path}: t = {row['t_s']}: the boresight misses the Earth")
            lat, lon, _ = geodetic(g)
            dlon = (lon - num(row, "target_lon_deg") + 180.0) % 360.0 - 180.0
            worst["target"] = max(worst["target"], abs(lat - num(row, "target_lat_deg")),
                                  abs(dlon) * math.cos(math.radians(lat)))
            targets += 1
        if 0 < i < len(rows) - 1:
            a, b = rows[i - 1], rows[i + 1]
            if a["route"] != row["route"] or b["route"] != row["route"]:
                continue  # differences across a join mix two stretches
            ts = (num(a, "t_s"), num(row, "t_s"), num(b, "t_s"))
            dr = derivative(*ts, vec(a, "r_ecef", "_m"), vec(row, "r_ecef", "_m"), vec(b, "r_ecef", "_m"))
            v = vec(row, "v_ecef", "_m_s")
            worst["v"] = max(worst["v"], norm([x - y for x, y in zip(dr, v)]))
            # dq/dt = -1/2 (0, w) q for q = q_cam_from_eci (README's convention), w in camera axes.
            qa, qb, q = quat(a, "q_cam_from_eci"), quat(b, "q_cam_from_eci"), quat(row, "q_cam_from_eci")
            if sum(x * y for x, y in zip(qa, q)) < 0:
                qa = [-x for x in qa]
            if sum(x * y for x, y in zip(qb, q)) < 0:
                qb = [-x for x in qb]
            dq = derivative(*ts, qa, q, qb)
            w = [-2.0 * c for c in qmul(dq, qconj(q))[1:]]
            wc = vec(row, "w_cam_eci", "_rad_s")
            worst["w"] = max(worst["w"], norm([x - y for x, y in zip(w, wc)]))
    need(targets > 0, f"{path}: no route row with a target")
    need(worst["q"] < 1e-12, f"{path}: a quaternion is off unit norm by {worst['q']:.3g}")
    need(worst["target"] < 1e-7, f"{path}: the target is {worst['target']:.3g} deg from the boresight's ground point")
    need(worst["v"] < 0.05, f"{path}: v_ecef differs from d r_ecef/dt by {worst['v']:.3g} m/s")
    # Central differences at 0.5 s are good to ~1.5e-5 rad/s on the slews' jerk; the Earth's rate
    # (w_cam_ecef taken for w_cam_eci) is 7.3e-5 rad/s, a sign error twice the rate (1e-3..1e-2).
    need(worst["w"] < 3e-5, f"{path}: w_cam_eci differs from the quaternions' rate by {worst['w']:.3g} rad/s")
    return (f"{len(rows)} rows, {targets} targets within {worst['target']:.2g} deg of the boresight, "
            f"v {worst['v']:.2g} m/s, w {worst['w']:.2g} rad/s")


def mrp_to_quat(s):
    s2 = sum(x * x for x in s)
    return [(1 - s2) / (1 + s2)] + [2 * x / (1 + s2) for x in s]


def check_represent(fit_path, csv_path):
    with open(fit_path) as f:
        fit = json.load(f)
    need(fit.get("quaternion") == "q_eci_from_cam", f"{fit_path}: unexpected 'quaternion'")
    _, rows = read_csv(csv_path, GUIDANCE_COLUMNS)
    checked = 0
    msg = []
    for route in fit["routes"]:
        for key in ("max_angle_error_arcsec", "max_rate_error_deg_s", "intervals"):
            need(key in route, f"{fit_path}: a route without '{key}'")
        worst = 0.0
        for iv in route["intervals"]:
            c = iv["coefficients"]
            need(len(c) == 8 and all(len(k) == 3 for k in c), f"{fit_path}: not 8 x 3 coefficients")
            for row in rows:
                t = num(row, "t_s")
                if not (iv["t0_s"] <= t <= iv["t1_s"]) or row["route"] == "-1":
                    continue
                s = [sum(c[k][j] * (t - iv["t0_s"]) ** k for k in range(8)) for j in range(3)]
                q_fit = mrp_to_quat(s)
                q_csv = qconj(quat(row, "q_cam_from_eci"))  # q_eci_from_cam
                worst = max(worst, angle_between(q_fit, q_csv))
                checked += 1
        worst_arcsec = math.degrees(worst) * 3600
        need(worst_arcsec <= route["max_angle_error_arcsec"] * 1.01 + 1e-6,
             f"{fit_path}: the polynomials are {worst_arcsec:.3g} arcsec from the guidance, "
             f"more than the reported {route['max_angle_error_arcsec']:.3g}")
        msg.append(f"{worst_arcsec:.2g} <= {route['max_angle_error_arcsec']:.2g}")
    need(checked > 100, f"{fit_path}: only {checked} samples of the guidance inside the intervals")
    return f"{checked} samples; angle error (arcsec) measured here <= reported: " + ", ".join(msg)


IMV_COLUMNS = ["pitch_deg", "roll_deg", "valid", "yaw_deg", "long_left_mm_s", "long_right_mm_s",
               "trans_left_mm_s", "trans_right_mm_s"]


def check_imv_map(align_path, optimal_path):
    _, al = read_csv(align_path, IMV_COLUMNS)
    _, op = read_csv(optimal_path, IMV_COLUMNS)
    need(len(al) == len(op) == 25, f"expected 5 x 5 points, got {len(al)} and {len(op)}")
    grid = sorted({(num(r, "pitch_deg"), num(r, "roll_deg")) for r in al})
    need(grid == [(p, q) for p in (-20, -10, 0, 10, 20) for q in (-20, -10, 0, 10, 20)], f"grid {grid}")
    worst_long, worse = 0.0, 0
    for a, o in zip(al, op):
        need((a["pitch_deg"], a["roll_deg"]) == (o["pitch_deg"], o["roll_deg"]), "rows in different orders")
        if a["valid"] != "1" or o["valid"] != "1":
            continue
        worst_long = max(worst_long, abs(num(a, "long_left_mm_s")), abs(num(a, "long_right_mm_s")))
        ta = max(abs(num(a, "trans_left_mm_s")), abs(num(a, "trans_right_mm_s")))
        to = max(abs(num(o, "trans_left_mm_s")), abs(num(o, "trans_right_mm_s")))
        worse += to > ta + 1e-9
    # 002 eq 4.5: the alignment law zeroes the longitudinal residual at both edges.
    need(worst_long < 1e-6, f"alignment: longitudinal residual {worst_long:.3g} mm/s")
    need(worse == 0, f"optimal worse than alignment at {worse} points")
    return f"alignment longitudinal {worst_long:.2g} mm/s; optimal no worse at every valid point"


def check_summary(csv_path, json_path):
    header, rows = read_csv(csv_path, SIM_EXTRA)
    with open(json_path) as f:
        s = json.load(f)
    for k in SUMMARY_KEYS:
        need(k in s and isinstance(s[k], (int, float)) and math.isfinite(s[k]), f"{json_path}: '{k}' missing or not a number")
    imaging = [r for r in rows if r["route"] != "-1" and r["pointing_error_m"] != ""]
    need(imaging, f"{csv_path}: no imaging rows")
    m = max(num(r, "pointing_error_m") for r in imaging)
    # The summary's maximum is over every control period, the CSV's over its output step: not more.
    need(m <= s["max_pointing_error_m"] * (1 + 1e-12), f"CSV pointing {m} above the summary's {s['max_pointing_error_m']}")
    need(m >= 0.5 * s["max_pointing_error_m"], f"CSV pointing {m} far below the summary's {s['max_pointing_error_m']}")
    need(s["max_attitude_error_arcsec"] <= s["bound_attitude_error_arcsec"], "attitude error above its bound")
    need(0.0 <= s["saturated_fraction"] <= 1.0, "saturated_fraction outside [0, 1]")
    return f"{len(rows)} rows; pointing max {m:.3g} m in the CSV, {s['max_pointing_error_m']:.3g} m in the summary"


def kvn(path):
    with open(path) as f:
        lines = [(n, l.strip()) for n, l in enumerate(f, start=1) if l.strip()]
    return lines


def parse_epoch(text):
    base, _, frac = text.partition(".")
    t = datetime.datetime.strptime(base, "%Y-%m-%dT%H:%M:%S")
    return t.replace(tzinfo=datetime.timezone.utc).timestamp() + (float("0." + frac) if frac else 0.0)


def check_ccsds(path, csv_path, kind):
    lines = kvn(path)
    vers = "CCSDS_OEM_VERS" if kind == "oem" else "CCSDS_AEM_VERS"
    need(lines[0][1].split("=")[0].strip() == vers, f"{path}:1: does not start with {vers}")
    header = dict(tuple(x.strip() for x in l.split("=", 1)) for _, l in lines if "=" in l and not l.startswith("COMMENT"))
    for k in ("CREATION_DATE", "ORIGINATOR", "OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "TIME_SYSTEM",
              "START_TIME", "STOP_TIME"):
        need(k in header, f"{path}: no {k}")
    if kind == "oem":
        need(header.get("REF_FRAME") in ("GCRF", "EME2000", "ICRF"), f"{path}: REF_FRAME {header.get('REF_FRAME')}")
    else:
        for k in ("REF_FRAME_A", "REF_FRAME_B", "ATTITUDE_DIR", "ATTITUDE_TYPE"):
            need(k in header, f"{path}: no {k}")
        need(header["ATTITUDE_TYPE"] == "QUATERNION", f"{path}: ATTITUDE_TYPE {header['ATTITUDE_TYPE']}")
    texts = [l for _, l in lines]
    need(texts.count("META_START") == texts.count("META_STOP") >= 1, f"{path}: unbalanced META_START/STOP")
    if kind == "aem":
        need(texts.count("DATA_START") == texts.count("DATA_STOP") >= 1, f"{path}: unbalanced DATA_START/STOP")
    # Data lines: an epoch and numbers, in time order inside [START_TIME, STOP_TIME].
    t0, t1 = parse_epoch(header["START_TIME"]), parse_epoch(header["STOP_TIME"])
    data, in_meta = [], False
    for n, l in lines:
        if l in ("META_START", "META_STOP"):
            in_meta = l == "META_START"
            continue
        if in_meta or "=" in l or l.startswith("COMMENT") or l in ("DATA_START", "DATA_STOP"):
            continue
        w = l.split()
        need(len(w) == (7 if kind == "oem" else 5), f"{path}:{n}: {len(w)} words")
        t = parse_epoch(w[0])
        need(t0 - 1e-6 <= t <= t1 + 1e-6, f"{path}:{n}: epoch outside START/STOP_TIME")
        need(not data or t > data[-1][0], f"{path}:{n}: epochs not increasing")
        data.append((t, [float(x) for x in w[1:]]))
    need(len(data) > 10, f"{path}: only {len(data)} data lines")
    # The same instants as the CSV rows (t_s from the first), the same states.
    _, rows = read_csv(csv_path, SIM_EXTRA)
    by_t = {round(num(r, "t_s"), 6): r for r in rows}
    worst, matched = 0.0, 0
    for t, x in data:
        r = by_t.get(round(t - data[0][0] + num(rows[0], "t_s"), 6))
        if r is None:
            continue
        matched += 1
        if kind == "oem":  # km and km/s
            worst = max(worst, norm([x[i] * 1e3 - v for i, v in enumerate(vec(r, "r_eci", "_m"))]))
        else:
            need(abs(norm(x) - 1) < 1e-9, f"{path}: quaternion of norm {norm(x)}")
            q = x if header.get("QUATERNION_TYPE", "FIRST") == "FIRST" else [x[3], x[0], x[1], x[2]]
            # ADM A2B: q turns frame A (GCRF) onto B (INSTRUMENT_1), so components go as
            # v_B = q* v_A q: the conjugate of q_cam_from_eci (v_cam = q v_eci q*).
            if header["ATTITUDE_DIR"] == "B2A":
                q = qconj(q)
            worst = max(worst, angle_between(q, qconj(quat(r, "q_cam_from_eci"))))
    need(matched >= 0.9 * len(data), f"{path}: only {matched} of {len(data)} epochs are rows of {csv_path}")
    if kind == "oem":
        need(worst < 1e-3, f"{path}: positions {worst:.3g} m from the CSV's r_eci")
    else:
        need(worst < 1e-9, f"{path}: attitudes {worst:.3g} rad from the CSV's q_cam_from_eci")
    return f"{len(data)} data lines, KVN blocks and keywords in place, {matched} equal to the CSV ({worst:.2g})"


def check_replay(path):
    _, rows = read_csv(path, REPLAY_COLUMNS)
    worst_q, worst_t, worst_v = 0.0, 0.0, 0.0
    full = [r for r in rows if r["gap"] == "0" and r["r_eci_x_m"] != ""]
    need(len(full) > 10, f"{path}: only {len(full)} rows outside gaps")
    t_ref, utc_ref = num(full[0], "t_s"), parse_epoch(full[0]["time_utc"].rstrip("Z"))
    for i, r in enumerate(full):
        if r["q_body_from_eci_w"] != "":
            worst_q = max(worst_q, abs(norm(quat(r, "q_body_from_eci")) - 1))
        worst_t = max(worst_t, abs((parse_epoch(r["time_utc"].rstrip("Z")) - utc_ref) - (num(r, "t_s") - t_ref)))
        if 0 < i < len(full) - 1:
            a, b = full[i - 1], full[i + 1]
            ts = (num(a, "t_s"), num(r, "t_s"), num(b, "t_s"))
            dr = derivative(*ts, vec(a, "r_eci", "_m"), vec(r, "r_eci", "_m"), vec(b, "r_eci", "_m"))
            worst_v = max(worst_v, norm([x - y for x, y in zip(dr, vec(r, "v_eci", "_m_s"))]))
    need(worst_q < 1e-9, f"{path}: quaternion norm off by {worst_q}")
    need(worst_t < 2e-3, f"{path}: time_utc and t_s disagree by {worst_t} s")  # leap-free span
    need(worst_v < 1.0, f"{path}: v_eci differs from d r_eci/dt by {worst_v} m/s")
    return f"{len(rows)} rows; time_utc = t_s within {worst_t:.2g} s; v within {worst_v:.2g} m/s"


def iso_seconds(text):
    """UTC ISO 8601 (optional Z, any number of decimals) to POSIX seconds (no leap second)."""
    text = text.rstrip("Z")
    whole, _, frac = text.partition(".")
    t = datetime.datetime.strptime(whole, "%Y-%m-%dT%H:%M:%S").replace(tzinfo=datetime.timezone.utc)
    return t.timestamp() + (float("0." + frac) if frac else 0.0)


def check_czml(path, oem_path, csv_path, scenario):
    with open(path) as f:
        doc = json.load(f)
    need(isinstance(doc, list) and doc, f"{path}: not a JSON array of packets")
    need(doc[0].get("id") == "document" and doc[0].get("version") == "1.0", f"{path}: no document packet first")
    begin, end = (iso_seconds(x) for x in doc[0]["clock"]["interval"].split("/"))
    need(begin < end, f"{path}: the clock's interval is empty")
    ids = [p.get("id") for p in doc]
    need(len(ids) == len(set(ids)), f"{path}: packet ids repeat")
    sat = next(p for p in doc if p.get("id") == "satellite")
    pos = sat["position"]
    need(pos["referenceFrame"] == "INERTIAL", f"{path}: positions not INERTIAL")
    epoch = iso_seconds(pos["epoch"])
    c = pos["cartesian"]
    need(len(c) % 4 == 0 and len(c) >= 8, f"{path}: cartesian samples are not [t, x, y, z]...")
    samples = {round(c[i], 6): c[i + 1:i + 4] for i in range(0, len(c), 4)}
    times = [c[i] for i in range(0, len(c), 4)]
    need(all(a < b for a, b in zip(times, times[1:])), f"{path}: position times not increasing")
    need(abs(epoch + times[0] - begin) < 1e-3, f"{path}: positions do not start with the clock")
    # The OEM of `guidance --format oem` (GCRF, km) at the times both hold.
    common, worst_r = 0, 0.0
    oem_epoch0 = None
    for line in open(oem_path):
        parts = line.split()
        if len(parts) == 7 and parts[0][:4].isdigit() and "T" in parts[0]:
            t = iso_seconds(parts[0]) - epoch
            key = round(t, 6)
            if key in samples:
                r = [float(x) * 1e3 for x in parts[1:4]]
                worst_r = max(worst_r, norm([a - b for a, b in zip(r, samples[key])]))
                common += 1
    need(common >= 5, f"{path}: only {common} position times in common with {oem_path}")
    need(worst_r < 1e-3, f"{path}: positions differ from the OEM's by {worst_r:.3g} m")
    # Orientation: [X, Y, Z, W], body to Earth-fixed axes (CZML's Orientation).
    o = sat["orientation"]["unitQuaternion"]
    need(len(o) % 5 == 0, f"{path}: unitQuaternion samples are not [t, x, y, z, w]...")
    att = {round(o[i], 6): [o[i + 4], o[i + 1], o[i + 2], o[i + 3]] for i in range(0, len(o), 5)}  # -> (w, x, y, z)
    with open(scenario) as f:
        mount = json.load(f).get("camera", {}).get("mount_quat_cam_from_body", [1, 0, 0, 0])
    boresight_body = rotate(qconj(mount), [0.0, 0.0, 1.0])
    header, rows = read_csv(csv_path, GUIDANCE_COLUMNS)
    checked, worst_q = 0, 0.0
    for row in rows:
        key = round(num(row, "t_s"), 6)
        if key not in att:
            continue
        q = att[key]
        worst_q = max(worst_q, abs(norm(q) - 1.0))
        got = rotate(q, boresight_body)
        want = rotate(qconj(quat(row, "q_cam_from_ecef")), [0.0, 0.0, 1.0])
        worst_q = max(worst_q, norm([a - b for a, b in zip(got, want)]))
        checked += 1
    need(checked >= 10, f"{path}: only {checked} attitudes at the guidance's times")
    need(worst_q < 1e-9, f"{path}: the orientation misses the guidance's boresight by {worst_q:.3g}")
    # Each route's polyline: the guidance's targets of that route.
    routes = [p for p in doc if str(p.get("id", "")).startswith("route_") and "polyline" in p]
    need(routes, f"{path}: no route polyline")
    worst_t = 0.0
    for p in routes:
        index = p["id"].split("_")[1]
        deg = p["polyline"]["positions"]["cartographicDegrees"]
        targets = [(num(r, "target_lon_deg"), num(r, "target_lat_deg")) for r in rows
                   if r["route"] == index and r["target_lat_deg"] != ""]
        need(targets, f"{path}: route {index} has no guidance rows")
        for lon, lat in (targets[0], targets[-1]):
            best = min(math.hypot(((deg[i] - lon + 180) % 360) - 180, deg[i + 1] - lat) for i in range(0, len(deg), 3))
            worst_t = max(worst_t, best)
    need(worst_t < 1e-6, f"{path}: a route's polyline ends {worst_t:.3g} deg from its targets")
    swaths = [p for p in doc if "_swath_" in str(p.get("id", ""))]
    need(swaths, f"{path}: no swath polygon")
    for p in swaths:
        ring = p["polygon"]["positions"]["cartographicDegrees"]
        need(len(ring) >= 12 and len(ring) % 3 == 0, f"{path}: {p['id']}: a polygon of fewer than 4 points")
        rgba = p["polygon"]["material"]["solidColor"]["color"]["rgba"]
        need(len(rgba) == 4 and all(0 <= x <= 255 for x in rgba), f"{path}: {p['id']}: bad colour")
    return (f"{len(doc)} packets, positions = OEM to {worst_r:.2g} m at {common} times, "
            f"orientation = guidance boresight to {worst_q:.2g} at {checked} times, {len(routes)} routes, "
            f"{len(swaths)} swath polygons")


def check_kml(path, czml_path):
    import xml.etree.ElementTree as ET
    ns = {"k": "http://www.opengis.net/kml/2.2", "gx": "http://www.google.com/kml/ext/2.2"}
    root = ET.parse(path).getroot()
    need(root.tag == "{http://www.opengis.net/kml/2.2}kml", f"{path}: the root is not KML 2.2")
    docs = root.findall("k:Document", ns)
    need(len(docs) == 1, f"{path}: not one Document")
    for span in root.iter("{http://www.opengis.net/kml/2.2}TimeSpan"):
        b, e = (iso_seconds(span.find(f"k:{x}", ns).text) for x in ("begin", "end"))
        need(b <= e, f"{path}: a TimeSpan ends before it begins")
    for coords in root.iter("{http://www.opengis.net/kml/2.2}coordinates"):
        pts = [tuple(float(v) for v in p.split(",")) for p in coords.text.split()]
        need(pts, f"{path}: empty coordinates")
        need(all(-180 <= lon <= 180 and -90 <= lat <= 90 for lon, lat, _ in pts), f"{path}: a point out of range")
    rings = list(root.iter("{http://www.opengis.net/kml/2.2}LinearRing"))
    for ring in rings:
        pts = ring.find("k:coordinates", ns).text.split()
        need(len(pts) >= 4 and pts[0] == pts[-1], f"{path}: a ring is not closed")
    track = root.find(".//gx:Track", ns)
    need(track is not None, f"{path}: no satellite track")
    whens, coords = track.findall("k:when", ns), track.findall("gx:coord", ns)
    need(len(whens) == len(coords) > 1, f"{path}: gx:Track has {len(whens)} times for {len(coords)} points")
    heights = [float(c.text.split()[2]) for c in coords]
    need(all(1e5 < h < 5e7 for h in heights), f"{path}: the satellite is not in orbit: {min(heights):.0f} m")
    with open(czml_path) as f:
        czml = json.load(f)
    czml_routes = sum(1 for p in czml if str(p.get("id", "")).startswith("route_") and "polyline" in p)
    czml_swaths = sum(1 for p in czml if "_swath_" in str(p.get("id", "")))
    routes_folder = next(f for f in docs[0].findall("k:Folder", ns) if f.find("k:name", ns).text == "Routes")
    need(len(routes_folder.findall("k:Folder", ns)) == czml_routes, f"{path}: not the CZML's {czml_routes} routes")
    need(len(rings) == czml_swaths, f"{path}: {len(rings)} swath rings, the CZML has {czml_swaths}")
    return f"{czml_routes} routes, {len(rings)} swath rings, a track of {len(coords)} points at {min(heights) / 1e3:.0f}-{max(heights) / 1e3:.0f} km"


def check_report(folder, csv_path):
    import html.parser
    import os
    import struct

    class Tables(html.parser.HTMLParser):
        def __init__(self):
            super().__init__()
            self.tables, self.images, self.cell = [], [], None

        def handle_starttag(self, tag, attrs):
            a = dict(attrs)
            if tag == "table":
                self.tables.append([])
            elif tag == "tr" and self.tables:
                self.tables[-1].append([])
            elif tag in ("td", "th"):
                self.cell = ""
            elif tag == "img":
                self.images.append(a.get("src", ""))

        def handle_endtag(self, tag):
            if tag in ("td", "th") and self.cell is not None and self.tables and self.tables[-1]:
                self.tables[-1][-1].append(self.cell.strip())
                self.cell = None

        def handle_data(self, data):
            if self.cell is not None:
                self.cell += data

    page = Tables()
    with open(os.path.join(folder, "report.html"), encoding="utf-8") as f:
        page.feed(f.read())
    need(page.tables, f"{folder}/report.html: no table")
    routes = page.tables[0]
    need(routes[0][:4] == ["#", "name", "kind", "law"] and routes[0][-1] == "verdict",
         f"{folder}/report.html: the first table is not the routes' table: {routes[0]}")
    header, rows = read_csv(csv_path, GUIDANCE_COLUMNS)
    files = {r["route"] for r in rows if r["route"] != "-1"}
    need(len(routes) - 1 == len(files), f"{folder}: {len(routes) - 1} routes in the table, {len(files)} in the guidance")
    col = routes[0].index("guidance smear, px")
    for row in routes[1:]:
        need(row[-1] in ("pass", "marginal", "fail", "no answer"), f"{folder}: verdict '{row[-1]}'")
        smear = max(float(r["smear_max_px"]) for r in rows if r["route"] == row[0])
        shown = float(row[col])
        need(abs(shown - smear) <= 5e-3 * max(1.0, smear), f"{folder}: route {row[0]}: smear {shown} in the report, {smear} in guidance.csv")
    need(len(page.images) >= 4 * len(files), f"{folder}: {len(page.images)} pictures for {len(files)} routes")
    for src in page.images:
        path = os.path.join(folder, src)
        need(os.path.isfile(path), f"{folder}: the picture {src} is not beside the report")
        with open(path, "rb") as f:
            head = f.read(24)
        need(head[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG")
        w, h = struct.unpack(">II", head[16:24])
        need(w >= 200 and h >= 100, f"{path}: {w}x{h} is too small to read")
    mc = [t for t in page.tables if t and t[0][:2] == ["figure", "mean"]]
    need(mc and len(mc[0]) > 3, f"{folder}: no Monte Carlo table")
    with open(os.path.join(folder, "report.pdf"), "rb") as f:
        pdf = f.read()
    need(pdf.startswith(b"%PDF-") and pdf.rstrip().endswith(b"%%EOF"), f"{folder}/report.pdf: not a PDF")
    pages = pdf.count(b"/Type /Page\n") + pdf.count(b"/Type /Page ") + pdf.count(b"/Type/Page")
    need(pages >= 2, f"{folder}/report.pdf: {pages} page(s)")
    return (f"{len(routes) - 1} routes (smear = guidance.csv's), {len(page.images)} pictures, "
            f"Monte Carlo {len(mc[0]) - 1} figures, PDF {len(pdf) // 1024} KiB, {pages} pages")


def main(argv):
    checks = {"guidance": check_guidance, "represent": check_represent, "imv-map": check_imv_map,
              "summary": check_summary, "replay": check_replay,
              "oem": lambda p, c: check_ccsds(p, c, "oem"), "aem": lambda p, c: check_ccsds(p, c, "aem"),
              "czml": check_czml, "kml": check_kml, "report": check_report}
    if len(argv) < 2 or argv[1] not in checks:
        print(__doc__)
        return 2
    try:
        print("ok:", checks[argv[1]](*argv[2:]))
        return 0
    except Fail as e:
        print("FAILED:", e)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
