"""Random FMI 3.0 call sequences against the packaged FMUs (target/fmu/*.fmu), seeded.

Each trial is its own process (fork) with a timeout and an address-space limit: it instantiates one to
three instances and makes a random sequence of calls through ctypes, as a careless master would: call
order, value references (also unknown ones and ones of another type), NaN/inf/huge/negative/out-of-range
values for every variable (multi-value sets included), Boolean bytes 2 and 255, step sizes 0, negative,
NaN, inf, 1e-300, 1e4 s and wrong communication points, FMU-state get/set/free/serialize/deserialize
(also truncated and corrupted bytes), debug logging with unknown categories, reset, terminate.

Counted, and all must be 0:
  crashes           the trial process died (signal or exit without a result)
  hangs             the trial did not finish within TIMEOUT_S
  fatal             a call returned fmi3Fatal (a contained panic: a bug all the same)
  nonfinite_ok      fmi3GetFloat64 returned OK with a non-finite value
  invalid_ok        a call with invalid input returned OK: a value outside the model description's
                    min/max, non-finite, not an enumeration item; a set of an output, the time, an
                    unknown value reference, a fixed parameter after initialization; a doStep with a
                    bad step size or communication point

    python3 fmu/tests/fuzz_fmi3.py [trials per FMU]      (FUZZ_SEED=<n> changes the seeds;
    FUZZ_VERBOSE=<FMU>:<seed> replays one trial printing every call)
"""
import ctypes as C
import math
import multiprocessing as mp
import os
import random
import resource
import shutil
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description

ROOT = Path(__file__).resolve().parents[2]
TRIALS = int(sys.argv[1]) if len(sys.argv) > 1 else 200
TIMEOUT_S = 30.0
MEMORY_LIMIT_B = 4 << 30
SEED0 = int(os.environ.get("FUZZ_SEED", "1"))
OK, WARNING, DISCARD, ERROR, FATAL = range(5)

LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_int, C.c_char_p, C.c_char_p)
P = C.c_void_p
VR = C.POINTER(C.c_uint32)
SIGNATURES = {
    "fmi3InstantiateCoSimulation": (P, [C.c_char_p, C.c_char_p, C.c_char_p, C.c_uint8, C.c_uint8, C.c_uint8, C.c_uint8, VR, C.c_size_t, P, LOGGER, P]),
    "fmi3FreeInstance": (None, [P]),
    "fmi3SetDebugLogging": (C.c_int, [P, C.c_uint8, C.c_size_t, C.POINTER(C.c_char_p)]),
    "fmi3EnterInitializationMode": (C.c_int, [P, C.c_uint8, C.c_double, C.c_double, C.c_uint8, C.c_double]),
    "fmi3ExitInitializationMode": (C.c_int, [P]),
    "fmi3Terminate": (C.c_int, [P]),
    "fmi3Reset": (C.c_int, [P]),
    "fmi3EnterEventMode": (C.c_int, [P]),
    "fmi3GetContinuousStates": (C.c_int, [P, C.POINTER(C.c_double), C.c_size_t]),
    "fmi3DoStep": (C.c_int, [P, C.c_double, C.c_double, C.c_uint8, C.POINTER(C.c_uint8), C.POINTER(C.c_uint8), C.POINTER(C.c_uint8), C.POINTER(C.c_double)]),
    "fmi3GetFMUState": (C.c_int, [P, C.POINTER(P)]),
    "fmi3SetFMUState": (C.c_int, [P, P]),
    "fmi3FreeFMUState": (C.c_int, [P, C.POINTER(P)]),
    "fmi3SerializedFMUStateSize": (C.c_int, [P, P, C.POINTER(C.c_size_t)]),
    "fmi3SerializeFMUState": (C.c_int, [P, P, C.POINTER(C.c_uint8), C.c_size_t]),
    "fmi3DeserializeFMUState": (C.c_int, [P, C.POINTER(C.c_uint8), C.c_size_t, C.POINTER(P)]),
}
CTYPE = {"Float64": C.c_double, "Int32": C.c_int32, "Enumeration": C.c_int64, "Boolean": C.c_uint8}
CALL = {"Float64": "Float64", "Int32": "Int32", "Enumeration": "Int64", "Boolean": "Boolean"}
for t, ct in CTYPE.items():
    SIGNATURES[f"fmi3Get{CALL[t]}"] = (C.c_int, [P, VR, C.c_size_t, C.POINTER(ct), C.c_size_t])
    SIGNATURES[f"fmi3Set{CALL[t]}"] = (C.c_int, [P, VR, C.c_size_t, C.POINTER(ct), C.c_size_t])


class Var:
    def __init__(self, v):
        self.name, self.vr, self.type = v.name, v.valueReference, v.type
        self.causality, self.variability = v.causality, v.variability or "continuous"
        num = float if self.type == "Float64" else int
        self.min = num(v.min) if v.min is not None else None
        self.max = num(v.max) if v.max is not None else None
        self.start = (v.start in ("true", "1")) if self.type == "Boolean" else (num(v.start) if v.start is not None else None)
        self.items = [int(i.value) for i in v.declaredType.items] if self.type == "Enumeration" else None

    def settable_in(self, state):
        if self.causality == "input":
            return state in ("instantiated", "initialization", "step")
        if self.causality == "parameter":
            return state in ("instantiated", "initialization") or (state == "step" and self.variability == "tunable")
        return False

    def valid(self, x):
        """Whether x is a valid value by the model description alone."""
        if self.type == "Float64" and not math.isfinite(x):
            return False
        if self.min is not None and x < self.min or self.max is not None and x > self.max:
            return False
        return self.items is None or x in self.items

    def candidates(self, rnd):
        """A value: valid ones most of the time, then every kind of garbage."""
        lo, hi = self.min, self.max
        if self.type == "Boolean":
            return rnd.choice([0, 1, 1, 0, 2, 255])
        if self.type == "Enumeration":
            good = self.items
            bad = [min(good) - 1, max(good) + 1, 0, -1, 1 << 62, -(1 << 62)]
            return rnd.choice(good) if rnd.random() < 0.6 else rnd.choice(bad)
        if self.type == "Int32":
            s = self.start if self.start is not None else 0
            good = [x for x in (s, lo, hi, s + 1, s - 1) if x is not None and self.valid(x)] or [s]
            bad = [0, -1, 2**31 - 1, -(2**31), 1000000] + [x for x in ((lo - 1) if lo is not None else None, (hi + 1) if hi is not None else None) if x is not None and -(2**31) <= x < 2**31]
            return rnd.choice(good) if rnd.random() < 0.6 else rnd.choice(bad)
        s = self.start if self.start is not None else 0.0
        good = [s, s, s * (1 + 1e-3 * rnd.uniform(-1, 1)), s * rnd.uniform(0.5, 2.0)]
        good += [x for x in (lo, hi) if x is not None]
        if lo is not None and hi is not None:
            good.append(rnd.uniform(lo, hi))
        good = [x for x in good if self.valid(x)] or [s]
        bad = [math.nan, math.inf, -math.inf, 1e308, -1e308, 1e12, -1e12, -1.0, 0.0, -0.0, 1e-300, -s]
        bad += [x for x in ((lo - abs(lo) * 0.5 - 1) if lo is not None else None, (hi + abs(hi) * 0.5 + 1) if hi is not None else None) if x is not None]
        return rnd.choice(good) if rnd.random() < 0.6 else rnd.choice(bad)


class Fmu:
    def __init__(self, path):
        self.md = read_model_description(str(path))
        self.id = self.md.coSimulation.modelIdentifier
        self.dir = extract(str(path))
        self.lib_path = Path(self.dir) / "binaries" / "x86_64-linux" / f"{self.id}.so"
        self.vars = [Var(v) for v in self.md.modelVariables]
        self.by_vr = {v.vr: v for v in self.vars}
        self.categories = [c.name for c in self.md.logCategories]
        self.step_s = float(self.md.defaultExperiment.stepSize)


class Counts(dict):
    def add(self, key, n=1):
        self[key] = self.get(key, 0) + n


def trial(fmu, seed, verbose=False):
    """One random call sequence; returns the counts."""
    rnd = random.Random(seed)
    lib = C.CDLL(str(fmu.lib_path))
    f = {}
    for name, (res, args) in SIGNATURES.items():
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = res, args
        f[name] = fn
    n = Counts(calls=0, fatal=0, nonfinite_ok=0, invalid_ok=0, steps_ok=0, inits_ok=0, states_serialized=0)
    log = LOGGER(lambda env, status, cat, msg: print(f"    log {status}: {msg.decode(errors='replace')}") if verbose else None)
    token = fmu.md.guid.encode()

    def call(name, *args, bad=False):
        """Calls `name`; `bad`: the arguments are invalid, so OK would be wrong."""
        if verbose:
            print(f"  {name}{tuple(a if isinstance(a, (int, float, bytes)) else '.' for a in args[1:])}", end="", flush=True)
        s = f[name](*args)
        n.add("calls")
        if verbose:
            print(f" -> {s}{' (invalid input)' if bad else ''}")
        if s == FATAL:
            n.add("fatal")
        if bad and s == OK:
            n.add("invalid_ok")
            if verbose:
                print("  ^^^ invalid input accepted")
        return s

    def new_instance():
        ptr = f["fmi3InstantiateCoSimulation"](b"fuzz", token, None, 0, rnd.choice([0, 1]), 0, 0, None, 0, None, log, None)
        n.add("calls")
        return {"ptr": ptr, "state": "instantiated", "time": 0.0} if ptr else None

    insts = [i for i in (new_instance() for _ in range(rnd.choice([1, 1, 1, 2, 3]))) if i]
    states = []  # (pointer, record of the instance when saved)
    bogus = f["fmi3InstantiateCoSimulation"](b"fuzz", b"{not the token}", None, 0, 0, 0, 0, None, 0, None, log, None)
    if bogus:
        n.add("invalid_ok")
    settable_types = sorted({v.type for v in fmu.vars})
    all_vr = [v.vr for v in fmu.vars]

    def pick_vrs(ty):
        k = rnd.choice([1, 1, 1, 2, 3, 4])
        out = []
        for _ in range(k):
            r = rnd.random()
            if r < 0.05:
                out.append(rnd.choice([99999, 4294967295, max(all_vr) + 1]))
            elif r < 0.1:
                out.append(rnd.choice(all_vr))
            else:
                same = [v.vr for v in fmu.vars if v.type == ty]
                out.append(rnd.choice(same))
        return out

    def do_set(inst):
        ty = rnd.choice(settable_types)
        vrs = pick_vrs(ty)
        vals = []
        bad = False
        for r in vrs:
            v = fmu.by_vr.get(r)
            x = v.candidates(rnd) if v is not None and v.type == ty else 0
            vals.append(x)
            known = inst["state"] in ("instantiated", "initialization", "step", "terminated", "failed")
            if v is None or v.type != ty:
                bad = True
            elif v.causality in ("output", "independent", "local"):
                bad = True
            elif known and not v.settable_in(inst["state"]):
                bad = True
            elif ty != "Boolean" and not v.valid(x):
                bad = True
        arr = (CTYPE[ty] * len(vals))(*vals)
        vr_arr = (C.c_uint32 * len(vrs))(*vrs)
        r = rnd.random()
        nv = len(vals) + 1 if r < 0.03 else len(vals)
        if r > 0.98:
            vr_arr, arr, bad = (None, arr, True) if r > 0.99 else (vr_arr, None, True)  # NULL array
        return call(f"fmi3Set{CALL[ty]}", inst["ptr"], vr_arr, len(vrs), arr, nv, bad=bad or nv != len(vrs))

    def do_get(inst):
        ty = rnd.choice(settable_types)
        vrs = pick_vrs(ty)
        arr = (CTYPE[ty] * len(vrs))()
        if rnd.random() < 0.02:
            return call(f"fmi3Get{CALL[ty]}", inst["ptr"], None, len(vrs), arr, len(vrs), bad=True)
        s = call(f"fmi3Get{CALL[ty]}", inst["ptr"], (C.c_uint32 * len(vrs))(*vrs), len(vrs), arr, len(vrs))
        if s == OK and ty == "Float64" and not all(math.isfinite(x) for x in arr):
            n.add("nonfinite_ok")
            if verbose:
                print(f"  ^^^ non-finite {list(arr)} from {[fmu.by_vr[r].name for r in vrs]}")
        return s

    def do_step(inst):
        h = rnd.choice([fmu.step_s] * 6 + [fmu.step_s * rnd.randint(2, 50), 1e-5, 1e-4, 1e-3, 0.0, -fmu.step_s, math.nan, math.inf, -math.inf, 1e4, 1e-300, 1e300])
        t = inst["time"]
        r = rnd.random()
        if r < 0.05:
            t = rnd.choice([math.nan, math.inf, t + 1.0, t - 1.0, -1.0])
        bad = (
            not (math.isfinite(h) and h > 0)
            or not math.isfinite(t)
            or (inst["state"].startswith("step") and abs(t - inst["time"]) > 1e-9 * max(abs(t), h))
            or inst["state"] in ("instantiated", "initialization", "terminated", "failed")
        )
        flags = [C.c_uint8() for _ in range(3)]
        last = C.c_double()
        s = call("fmi3DoStep", inst["ptr"], t, h, rnd.choice([0, 1, 2]), *(C.byref(x) for x in flags), C.byref(last), bad=bad)
        if s == OK and inst["state"].startswith("step"):
            inst.update(state="step", time=t + h)
            n.add("steps_ok")
        elif s == ERROR and inst["state"].startswith("step"):
            inst["state"] = "step?"  # refused (usable) or failed: not known here
        return s

    def do_state(inst):
        op = rnd.random()
        if op < 0.35 or not states:
            st = P()
            if call("fmi3GetFMUState", inst["ptr"], C.byref(st)) == OK:
                states.append([st, dict(inst)])
        elif op < 0.6:
            st, rec = rnd.choice(states)
            if call("fmi3SetFMUState", inst["ptr"], st) == OK:
                inst.update({k: v for k, v in rec.items() if k != "ptr"})
        elif op < 0.75:
            k = rnd.randrange(len(states))
            st = states.pop(k)[0]
            call("fmi3FreeFMUState", inst["ptr"], C.byref(st))
        else:
            st, rec = rnd.choice(states)
            size = C.c_size_t()
            if call("fmi3SerializedFMUStateSize", inst["ptr"], st, C.byref(size)) != OK:
                return
            buf = (C.c_uint8 * max(size.value, 1))()
            if call("fmi3SerializeFMUState", inst["ptr"], st, buf, size.value) != OK:
                return
            n.add("states_serialized")
            corrupt = rnd.random()
            length = size.value
            if corrupt < 0.2:
                length = rnd.randrange(size.value)
            elif corrupt < 0.4:
                buf[rnd.randrange(size.value)] ^= 1 << rnd.randrange(8)
            back = P()
            s = call("fmi3DeserializeFMUState", inst["ptr"], buf, length, C.byref(back), bad=corrupt < 0.4)
            if s == OK:
                states.append([back, dict(rec)])

    for _ in range(rnd.randint(30, 100)):
        if not insts:
            break
        inst = rnd.choice(insts)
        p = inst["ptr"]
        st = inst["state"]
        w = {
            "set": 30, "get": 20, "state": 6, "log": 2, "misc": 2, "free": 1,
            "enter": 12 if st == "instantiated" else 1,
            "exit": 12 if st == "initialization" else 1,
            "step": 60 if st.startswith("step") else 2,
        }
        op = rnd.choices(list(w), weights=list(w.values()))[0]
        if op == "set":
            do_set(inst)
        elif op == "get":
            do_get(inst)
        elif op == "enter":
            start = rnd.choice([0.0] * 8 + [math.nan, 1.0, -1.0])
            stop_defined = rnd.choice([0, 0, 1, 2])
            stop = rnd.choice([1.0, 10.0, math.nan, -1.0])
            bad = not math.isfinite(start) or (stop_defined and not (math.isfinite(stop) and stop >= start)) or st not in ("instantiated", "?")
            if call("fmi3EnterInitializationMode", p, 0, 0.0, start, stop_defined, stop, bad=bad) == OK:
                inst.update(state="initialization", time=start)
        elif op == "exit":
            s = call("fmi3ExitInitializationMode", p, bad=st not in ("initialization", "?"))
            if s == OK:
                inst["state"] = "step"
                n.add("inits_ok")
            elif st == "initialization":
                inst["state"] = "failed"
        elif op == "step":
            do_step(inst)
        elif op == "state":
            do_state(inst)
        elif op == "log":
            names = [rnd.choice(fmu.categories + [b"logNoSuchCategory".decode(), ""]) for _ in range(rnd.randint(0, 3))]
            bad = any(x not in fmu.categories for x in names)
            arr = (C.c_char_p * max(len(names), 1))(*[x.encode() for x in names])
            call("fmi3SetDebugLogging", p, rnd.choice([0, 1, 2]), len(names), arr, bad=bad)
        elif op == "misc":
            r = rnd.random()
            if r < 0.3:
                if call("fmi3Terminate", p, bad=st not in ("step", "step?", "?")) == OK:
                    inst["state"] = "terminated"
            elif r < 0.6:
                if call("fmi3Reset", p) == OK:
                    inst.update(state="instantiated", time=0.0)
            elif r < 0.8:
                call("fmi3EnterEventMode", p, bad=True)
            else:
                call("fmi3GetContinuousStates", p, (C.c_double * 4)(), 4, bad=True)
        elif op == "free":
            f["fmi3FreeInstance"](p)
            insts.remove(inst)
            new = new_instance()
            if new:
                insts.append(new)
    for st, _ in states:
        if insts:
            call("fmi3FreeFMUState", insts[0]["ptr"], C.byref(st))
    for inst in insts:
        f["fmi3FreeInstance"](inst["ptr"])
    return n


def child(fmu, seed, conn):
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_B, MEMORY_LIMIT_B))
    try:
        conn.send(dict(trial(fmu, seed)))
    except Exception:  # a bug of this script, not of the FMU: reported, and the test fails
        import traceback

        conn.send({"harness_error": traceback.format_exc()})
    conn.close()
    os._exit(0)


def receive(conn):
    try:
        return conn.recv() if conn.poll() else None
    except EOFError:
        return None


def run(fmu, trials):
    """Runs the trials, two processes at a time; returns the totals and the seeds that failed."""
    ctx = mp.get_context("fork")
    total = Counts(trials=0, crashes=0, hangs=0)
    failed = []
    pending = list(range(SEED0, SEED0 + trials))
    running = []
    while pending or running:
        while pending and len(running) < max(os.cpu_count() or 1, 1):
            seed = pending.pop(0)
            a, b = ctx.Pipe(duplex=False)
            proc = ctx.Process(target=child, args=(fmu, seed, b))
            proc.start()
            b.close()
            running.append((proc, a, seed, time.monotonic()))
        for item in list(running):
            proc, conn, seed, t0 = item
            result = receive(conn)
            if result is None and proc.is_alive() and time.monotonic() - t0 < TIMEOUT_S:
                continue
            if result is None and proc.is_alive():
                proc.kill()
                total.add("hangs")
                failed.append((seed, "hang"))
            proc.join()
            if result is None:
                result = receive(conn)  # finished between the two looks
            if result is None and not any(s == seed for s, _ in failed):
                total.add("crashes")
                failed.append((seed, f"crash (exit code {proc.exitcode})"))
            if result is not None and "harness_error" in result:
                total.add("harness_errors")
                failed.append((seed, result["harness_error"]))
            elif result is not None:
                for k, v in result.items():
                    total.add(k, v)
                if result["fatal"] or result["nonfinite_ok"] or result["invalid_ok"]:
                    failed.append((seed, {k: result[k] for k in ("fatal", "nonfinite_ok", "invalid_ok") if result[k]}))
            total.add("trials")
            conn.close()
            running.remove(item)
        time.sleep(0.002)
    return total, failed


def main():
    fmus = [Fmu(p) for p in sorted((ROOT / "target" / "fmu").glob("*.fmu"))]
    if not fmus:
        sys.exit("no FMUs in target/fmu: run `cargo xtask fmu` first")
    replay = os.environ.get("FUZZ_VERBOSE")
    if replay:
        name, seed = replay.split(":")
        print(dict(trial(next(f for f in fmus if f.id == name), int(seed), verbose=True)))
        return
    bad = False
    t_all = time.monotonic()
    for fmu in fmus:
        t0, cpu0 = time.monotonic(), resource.getrusage(resource.RUSAGE_CHILDREN)
        total, failed = run(fmu, TRIALS)
        cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu_s = cpu1.ru_utime + cpu1.ru_stime - cpu0.ru_utime - cpu0.ru_stime
        keys = ("crashes", "hangs", "fatal", "nonfinite_ok", "invalid_ok", "harness_errors")
        print(f"fuzz {fmu.id}: {total['trials']} trials, " + ", ".join(f"{k} {total.get(k, 0)}" for k in keys)
              + f" ({total.get('calls', 0)} calls, {total.get('inits_ok', 0)} initializations, {total.get('steps_ok', 0)} steps OK, "
              f"{total.get('states_serialized', 0)} states serialized; {time.monotonic() - t0:.1f} s, {cpu_s:.1f} s CPU)")
        for seed, what in failed[:10]:
            print(f"  seed {seed}: {what}   (replay: FUZZ_VERBOSE={fmu.id}:{seed} python3 {Path(__file__).relative_to(ROOT)})")
        bad |= any(total.get(k, 0) for k in keys) or total["trials"] < TRIALS
    for fmu in fmus:
        shutil.rmtree(fmu.dir, ignore_errors=True)
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(f"fuzz: {time.monotonic() - t_all:.1f} s in all ({cpu.ru_utime + cpu.ru_stime:.1f} s CPU in the trials, {os.cpu_count()} cores)")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
