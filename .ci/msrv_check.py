#!/usr/bin/env python3
"""CI: the minimum Rust version the README states is the workspace's
`rust-version`, and nothing the build pulls in needs a newer one.

Only one toolchain can be installed on the CI machine, so the MSRV cannot be
built with directly. What is checked instead:

1. the README's "Rust toolchain (X or newer)" equals `rust-version` in
   Cargo.toml;
2. no package the build can compile for this machine (`cargo metadata
   --locked --filter-platform HOST`: dependencies behind a cfg that is not
   set, such as faer's `cfg(loom)` test dependency, are left out) declares
   a `rust-version` newer than it;
3. our own code uses no standard-library API stabilised after it: clippy's
   `incompatible_msrv` lint (on by default, and `.ci/run` runs clippy with
   `-D warnings`) reads the same `rust-version`.

Exit 1 with the offending packages named.
"""
import json
import re
import subprocess
import sys


def version(v):
    return tuple(int(x) for x in v.split("."))


def main():
    toml = open("Cargo.toml", encoding="utf-8").read()
    m = re.search(r'^rust-version\s*=\s*"([0-9.]+)"', toml, re.M)
    if not m:
        print("msrv: Cargo.toml [workspace.package] has no rust-version")
        return 1
    msrv = m.group(1)
    readme = open("README.md", encoding="utf-8").read()
    r = re.search(r"Rust toolchain \(([0-9.]+) or newer\)", readme)
    if not r or r.group(1) != msrv:
        print(f"msrv: README.md must say 'Rust toolchain ({msrv} or newer)' (Cargo.toml rust-version)")
        return 1
    host = next(
        line.split(":", 1)[1].strip()
        for line in subprocess.run(["rustc", "-vV"], check=True, capture_output=True, text=True).stdout.splitlines()
        if line.startswith("host:")
    )
    meta = json.loads(
        subprocess.run(
            ["cargo", "metadata", "--format-version", "1", "--locked", "--filter-platform", host],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
    )
    # the packages the resolved graph for this platform reaches
    built = {node["id"] for node in meta["resolve"]["nodes"]}
    newer = sorted(
        (p["name"], p["version"], p["rust_version"])
        for p in meta["packages"]
        if p["id"] in built and p.get("rust_version") and version(p["rust_version"]) > version(msrv)
    )
    if newer:
        print(f"msrv: these packages need a newer Rust than the stated {msrv}:")
        for name, v, rv in newer:
            print(f"  {name} {v} needs {rv}")
        print("raise rust-version in Cargo.toml and the README together, or pin older versions")
        return 1
    n = sum(1 for p in meta["packages"] if p["id"] in built and p.get("rust_version"))
    print(f"msrv OK: rust-version {msrv}; {n} packages declare one, none newer")
    return 0


if __name__ == "__main__":
    sys.exit(main())
