"""The table of bad inputs (bad_inputs.tsv): each row is one user mistake, fed
to sl2glsl or slrender in a fresh folder, with what the user must get back.

    bad_inputs_test.py --sl2glsl build/bin/sl2glsl --slrender build/bin/slrender --shared ../shared

Columns (tab-separated; # starts a comment line):
  name     what the case is
  tool     sl2glsl | slrender
  file     the input file written into the folder ("-": none)
  content  its text, with \\n \\t \\\\ escapes, or a generator:
             @empty              no bytes
             @garbage:N          N pseudo-random bytes (the same every run)
             @repeat:N:TEXT      TEXT N times
             @copy:PATH          a copy of PATH ({shared}, {source} expand)
             @folder             a folder of that name instead of a file (unreadable as a file)
             @gltf-bad:NAME      the broken model NAME of assets/make_gltf.py (write_bad_models),
                                 with the files it names beside it
           and inside text, {repeat:N:TEXT} stands for TEXT N times
  extra    more files: NAME=CONTENT||NAME=CONTENT (same content forms), or "-"
  args     the command line after the tool ({file} is the input)
  expect   error   exit 1, nothing written (no output image or stage file, no temporary file)
           usage   exit 2: a bad command line (and, as sl2glsl documents, an
                   input it cannot read), nothing written
           warning exit 0, the output is written, and the message says what fallback was used
           ok      exit 0, the output is written (input that is odd but valid)
  message  a regular expression the tool's standard error must match; {file}
           stands for the input's name, so a located message is "{file}:\\d+:"

Every case must end within its time limit (no hang), by an exit code (never a
signal: no crash), and with no sanitizer report. The tools run with the
validation layer on and a GPU watchdog of 20 s (SHADETREE_GPU_TIMEOUT).
"""
import argparse
import csv
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets"))
import make_gltf  # noqa: E402

ARGS = None
TABLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bad_inputs.tsv")
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUTPUTS = (".exr", ".tif", ".tiff", ".png", ".glsl", ".spv", ".json", ".dot", ".tex", ".tmp")


def unescape(text):
    text = re.sub(r"\{repeat:(\d+):([^}]*)\}", lambda m: m.group(2) * int(m.group(1)), text)
    return re.sub(r"\\(.)", lambda m: {"n": "\n", "t": "\t", "\\": "\\"}.get(m.group(1), m.group(0)), text)


def expand(text):
    return text.replace("{shared}", ARGS.shared).replace("{source}", SOURCE)


def make(path, content):
    if content == "@folder":
        os.makedirs(path)
        return
    if content.startswith("@gltf-bad:"):
        made = tempfile.mkdtemp(prefix="bad_gltf_")
        try:
            source, _ = make_gltf.write_bad_models(made)[content.split(":", 1)[1]]
            stem = os.path.splitext(os.path.basename(source))[0]
            for f in os.listdir(os.path.dirname(source)):
                if os.path.splitext(f)[0] == stem:
                    shutil.copy(os.path.join(os.path.dirname(source), f), os.path.join(os.path.dirname(path), f))
        finally:
            shutil.rmtree(made, ignore_errors=True)
        return
    if content == "@empty":
        data = b""
    elif content.startswith("@garbage:"):
        rng = random.Random(os.path.basename(path).encode())  # not the folder's random name: the same bytes every run
        data = bytes(rng.randrange(256) for _ in range(int(content.split(":")[1])))
    elif content.startswith("@repeat:"):
        _, n, text = content.split(":", 2)
        data = (unescape(text) * int(n)).encode()
    elif content.startswith("@copy:"):
        with open(expand(content[len("@copy:"):]), "rb") as f:
            data = f.read()
    else:
        data = expand(unescape(content)).encode()
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def cases():
    with open(TABLE, newline="") as f:
        rows = [r for r in csv.reader(f, delimiter="\t", quoting=csv.QUOTE_NONE) if r and not r[0].startswith("#")]
    for r in rows:
        if len(r) != 8:
            raise ValueError(f"bad_inputs.tsv: row {r[:1]} has {len(r)} columns, not 8")
    return rows


class BadInputs(unittest.TestCase):
    def test_the_table_has_the_cases_it_promises(self):
        rows = cases()
        self.assertGreaterEqual(len(rows), 50)
        names = [r[0] for r in rows]
        self.assertEqual(len(names), len(set(names)), "case names must be unique")
        tools = {r[1] for r in rows}
        self.assertEqual(tools, {"sl2glsl", "slrender"})

    def test_every_case(self):
        for name, tool, file, content, extra, args, expect, message in cases():
            with self.subTest(name):
                self.run_case(name, tool, file, content, extra, args, expect, message)

    def run_case(self, name, tool, file, content, extra, args, expect, message):
        work = tempfile.mkdtemp(prefix="bad_input_")
        try:
            if file != "-":
                make(os.path.join(work, file), content)
            if extra != "-":
                for item in extra.split("||"):
                    extra_name, extra_content = item.split("=", 1)
                    make(os.path.join(work, extra_name), extra_content)
            before = set(os.listdir(work))
            exe = ARGS.sl2glsl if tool == "sl2glsl" else ARGS.slrender
            argv = [exe] + [expand(a).replace("{file}", file) for a in args.split()]
            # A short watchdog: the table's scenes take well under a second, and a shader that never
            # ends must stop the render (docs/robustness.md).
            env = dict(os.environ, SHADETREE_VALIDATE="1", SHADETREE_CACHE="0", SHADETREE_GPU_TIMEOUT="20")
            try:
                r = subprocess.run(argv, cwd=work, env=env, capture_output=True, timeout=120)
            except subprocess.TimeoutExpired:
                self.fail(f"{name}: no answer within 120 s (a hang)")
            stderr = r.stderr.decode(errors="replace")
            self.assertGreaterEqual(r.returncode, 0, f"{name}: killed by signal {-r.returncode}:\n{stderr}")
            self.assertNotIn("Sanitizer", stderr, f"{name}: a sanitizer report:\n{stderr}")
            self.assertNotIn("terminate called", stderr, f"{name}: an uncaught exception:\n{stderr}")
            pattern = message.replace("{file}", re.escape(file))
            self.assertRegex(stderr, pattern, f"{name}: the message")
            written = sorted(set(os.listdir(work)) - before)
            if expect in ("error", "usage"):
                self.assertEqual(r.returncode, 1 if expect == "error" else 2, f"{name}: exit status\n{stderr}")
                self.assertEqual([w for w in written if w.endswith(OUTPUTS)], [], f"{name}: left output behind")
            elif expect in ("warning", "ok"):
                self.assertEqual(r.returncode, 0, f"{name}: exit status\n{stderr}")
                self.assertTrue(any(w.endswith(OUTPUTS) for w in written), f"{name}: wrote no output")
                self.assertEqual([w for w in written if ".tmp" in w], [], f"{name}: left a temporary file")
            else:
                self.fail(f"{name}: unknown expectation '{expect}'")
        finally:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--sl2glsl", required=True)
    parser.add_argument("--slrender", required=True)
    parser.add_argument("--shared", required=True)
    ARGS, rest = parser.parse_known_args()
    for key in ("sl2glsl", "slrender", "shared"):
        setattr(ARGS, key, os.path.abspath(getattr(ARGS, key)))
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
