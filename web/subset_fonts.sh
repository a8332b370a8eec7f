#!/usr/bin/env bash
# Regenerates assets/fonts/*.subset.ttf: egui's Ubuntu-Light and Hack (epaint_default_fonts 0.37)
# cut to the scripts the explorer shows (issue 12, a lighter page: 0.32 -> 0.08 MB gzipped).
# Kept: Basic Latin, Latin-1, Latin Extended-A, combining marks, Greek, punctuation, super- and
# subscripts, letterlike symbols, arrows, mathematical operators, technical symbols, geometric
# shapes, miscellaneous symbols, dingbats, and every non-ASCII character in a string literal of
# egui, egui_plot, eframe, epaint, this crate's src/ and assets/*.json (tests/app/contracts/logic.rs checks
# the crate's strings and the lessons against the result). Needs fonttools (PyPI):
#   pip install fonttools==4.69.1 && bash web/subset_fonts.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
reg=$(ls -d "${CARGO_HOME:-$HOME/.cargo}"/registry/src/*/ | head -1)
fonts="$reg/epaint_default_fonts-0.37.0/fonts"
[ -d "$fonts" ] || { echo "run a cargo build first (no $fonts)" >&2; exit 1; }
extra=$(python3 - "$reg" <<'PY'
import glob, os, sys
reg = sys.argv[1]
chars = set()
def scan(path):
    for f in glob.glob(path + "/**/*.rs", recursive=True):
        for line in open(f, encoding="utf-8", errors="ignore"):
            if line.strip().startswith("//"):
                continue
            for k, part in enumerate(line.split('"')):
                if k % 2 == 1:
                    chars.update(c for c in part if ord(c) > 126)
for crate in ["egui-0.37.0", "egui_plot-0.38.0", "eframe-0.37.0", "epaint-0.37.0"]:
    scan(os.path.join(reg, crate, "src"))
scan("src")
for f in glob.glob("assets/*.json"):
    chars.update(c for c in open(f, encoding="utf-8").read() if ord(c) > 126)
print(",".join("U+%04X" % ord(c) for c in sorted(chars)))
PY
)
ranges="U+0020-007E,U+00A0-017F,U+0300-036F,U+0370-03FF,U+2000-206F,U+2070-209F,U+20AC,U+2100-214F,U+2190-21FF,U+2200-22FF,U+2300-23FF,U+25A0-25FF,U+2600-26FF,U+2700-27BF,U+FFFD"
for f in Ubuntu-Light Hack-Regular; do
  pyftsubset "$fonts/$f.ttf" --unicodes="$ranges,$extra" \
    --layout-features='kern,liga,mark,mkmk,ccmp,locl' --no-hinting --desubroutinize \
    --output-file="assets/fonts/$f.subset.ttf"
  echo "$f: $(stat -c %s "$fonts/$f.ttf") -> $(stat -c %s "assets/fonts/$f.subset.ttf") bytes"
done
cp "$fonts/egui-icons.ttf" "$fonts/egui-icons.txt" "$fonts/UFL.txt" "$fonts/Hack-Regular.txt" assets/fonts/
