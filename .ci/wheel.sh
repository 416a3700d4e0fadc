#!/usr/bin/env bash
# The wheel a user installs, checked as a user would meet it:
#   1. build the abi3 manylinux2014 wheel with maturin and zig (both from PyPI), stripped;
#   2. `auditwheel show` it and fail unless it is tagged abi3 and manylinux;
#   3. install it into a fresh virtual environment whose PATH has no Rust toolchain, and from
#      /tmp run `footplan plan room20 --plot .../room.png` (a bundled scene by name) and a
#      Python check that the bundled scenes and the type stubs are installed.
# With FOOTPLAN_CI_SDIST=1 it also builds the sdist and installs it (that one compiles, so it
# needs the toolchain). Needs python3 >= 3.9 with venv and access to PyPI and crates.io.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD

build="target/venv-wheel-build"
echo "==> build tools in $build (maturin, ziglang, auditwheel)"
python3 -m venv --clear "$build"
"$build/bin/python" -m pip install --quiet --upgrade pip
"$build/bin/python" -m pip install --quiet "maturin>=1.9.4,<2" ziglang auditwheel

out="target/wheels-ci"
rm -rf "$out"
echo "==> maturin build --release --zig --compatibility manylinux2014"
PATH="$root/$build/bin:$PATH" "$build/bin/maturin" build --release --zig \
    --compatibility manylinux2014 --interpreter "$build/bin/python" --out "$out"
wheel=$(ls "$out"/footplan-*.whl)
echo "==> $(basename "$wheel"): $(du -k "$wheel" | cut -f1) KiB"
case "$(basename "$wheel")" in
    *-abi3-manylinux*) ;;
    *) echo "error: $wheel is not an abi3 manylinux wheel" >&2; exit 1 ;;
esac
"$build/bin/auditwheel" show "$wheel"

echo "==> fresh virtual environment without a Rust toolchain on PATH"
venv="target/venv-wheel"
python3 -m venv --clear "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet "$wheel[plot]"
# Keep only PATH entries that hold neither cargo nor rustc.
clean_path="$root/$venv/bin"
IFS=: read -r -a dirs <<< "$PATH"
for d in "${dirs[@]}"; do
    if [ -n "$d" ] && [ ! -x "$d/cargo" ] && [ ! -x "$d/rustc" ]; then
        clean_path="$clean_path:$d"
    fi
done
work=$(mktemp -d /tmp/footplan-wheel.XXXXXX)
trap 'rm -rf "$work"' EXIT
(
    cd /tmp
    export PATH="$clean_path" MPLBACKEND=Agg
    if command -v cargo >/dev/null || command -v rustc >/dev/null; then
        echo "error: a Rust toolchain is still on PATH" >&2
        exit 1
    fi
    echo "==> (in /tmp) footplan plan room20 --plot $work/room.png"
    footplan plan room20 --plot "$work/room.png"
    test "$(head -c 4 "$work/room.png" | od -An -c | tr -d ' ')" = "211PNG"
    footplan scenes
    python - <<'EOF'
import importlib.metadata as md
import pathlib

import footplan

pkg = pathlib.Path(footplan.__file__).parent
assert (pkg / "py.typed").is_file() and (pkg / "_core.pyi").is_file()
assert "room20" in footplan.scenes.names(), footplan.scenes.names()
assert footplan.scenes.path("room20").is_relative_to(pkg)
assert md.version("footplan") == footplan.__version__
meta = md.metadata("footplan")
assert meta["License-Expression"] == "MIT OR Apache-2.0", meta["License-Expression"]
files = {p.name for p in md.files("footplan")}
assert {"LICENSE-MIT", "LICENSE-APACHE"} <= files, files
print("installed wheel: footplan", footplan.__version__, "scenes:", ", ".join(footplan.scenes.names()))
EOF
)

if [ "${FOOTPLAN_CI_SDIST:-0}" = 1 ]; then
    echo "==> maturin sdist, then pip install it in a fresh virtual environment (compiles)"
    "$build/bin/maturin" sdist --out "$out"
    sdist=$(ls "$out"/footplan-*.tar.gz)
    python3 -m venv --clear target/venv-sdist
    target/venv-sdist/bin/python -m pip install --quiet "$sdist"
    (cd /tmp && "$root/target/venv-sdist/bin/footplan" plan room20)
fi
echo "wheel ok: $wheel"
