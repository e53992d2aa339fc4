#!/usr/bin/env bash
# Fetches MGR's sample data from four Debian 12 packages and converts what needs it.
#   tools/fetch-data.sh [DATA_DIR]        (default: <repo>/data)
# Needs apt-get, dpkg-deb and python3 but not root. docs/data.md describes every output.
# Each package is done once: a stamp in DATA_DIR/.stamps records that its outputs are
# complete, and outputs are built under a temporary name and renamed into place.
set -euo pipefail

tools="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
data="${1:-$(dirname "$tools")/data}"
# Bump when what a package turns into changes, so existing data dirs get rebuilt.
recipe=1

say() { echo "fetch-data: $*"; }
die() { echo "fetch-data: $*" >&2; exit 1; }

for tool in apt-get dpkg-deb python3 sha256sum; do
  command -v "$tool" >/dev/null || die "'$tool' not found (this script expects Debian 12)"
done
mkdir -p "$data/.debs" "$data/.stamps"
data="$(cd "$data" && pwd)"
# A killed run can leave these behind (its children may outlive the EXIT trap).
rm -rf "$data"/.new-* "$data"/.debs/*

# As root, apt drops to the _apt user, which cannot write into our mktemp folders;
# downloading as root is what it would fall back to anyway, minus the warning.
apt_opts=()
if [ "$(id -u)" -eq 0 ]; then apt_opts=(-o APT::Sandbox::User=root); fi

work="" staging="" deb_name=""
cleanup() { rm -rf ${work:+"$work"} ${staging:+"$staging"}; }
trap cleanup EXIT

# up_to_date PKG OUT KEY: the stamp exists, matches KEY, and OUT is there.
up_to_date() {
  [ -f "$data/.stamps/$1" ] && [ -e "$data/$2" ] &&
    [ "$(head -n 1 "$data/.stamps/$1")" = "$3" ]
}

# fetch PKG: download and unpack PKG; sets $root (the unpacked tree) and $staging
# (an empty folder next to the final output, so the last step is a rename).
fetch() {
  local pkg=$1 debs
  work="$(mktemp -d "$data/.debs/$pkg.XXXXXX")"
  if ! (cd "$work" && apt-get "${apt_opts[@]}" -q download "$pkg") >"$work/apt.log" 2>&1; then
    grep '^E:' "$work/apt.log" >&2 || true
    die "cannot download '$pkg' from the Debian archive (is the network up? try 'apt-get update')"
  fi
  debs=("$work/${pkg}"_*.deb)
  deb_name="${debs[0]##*/}"
  say "unpacking $deb_name"
  dpkg-deb -x "${debs[0]}" "$work/root"
  root="$work/root"
  staging="$data/.new-$pkg.$$"  # mkdir, not mktemp -d: outputs keep the umask's modes
  rm -rf "$staging"
  mkdir "$staging"
  cp "$root/usr/share/doc/$pkg/copyright" "$staging/copyright"
}

# finish PKG OUT KEY: move the staged folder to DATA_DIR/OUT, then write the stamp.
finish() {
  local pkg=$1 out=$2 key=$3
  rm -rf "${data:?}/${out:?}"
  mv "$staging" "$data/$out"
  printf '%s\n%s\n' "$key" "$deb_name" >"$data/.stamps/$pkg.tmp"
  mv "$data/.stamps/$pkg.tmp" "$data/.stamps/$pkg"
  rm -rf "$work"
  work="" staging=""
  did=1
}

# NIfTI-1 intent_code (header bytes 68-69) 1002 = NIFTI_INTENT_LABEL: a label atlas.
is_label_atlas() {
  python3 -c 'import gzip, struct, sys
h = gzip.open(sys.argv[1]).read(348)
sys.exit(struct.unpack("<h", h[68:70])[0] != 1002)' "$1"
}

did=0

# Cranium.inv3: an InVesalius project (CT + bone and skin masks) -> NRRD volumes.
key="recipe=$recipe converter=$(sha256sum <"$tools/convert_inv3.py" | cut -d' ' -f1)"
if ! up_to_date invesalius-examples cranium "$key"; then
  fetch invesalius-examples
  inv3="$(find "$root" -name Cranium.inv3 -print -quit)"
  [ -n "$inv3" ] || die "Cranium.inv3 is not in invesalius-examples"
  say "converting ${inv3#"$root"/}"
  if ! python3 "$tools/convert_inv3.py" "$inv3" "$staging" >"$staging/convert.log"; then
    cat "$staging/convert.log"
    die "converting Cranium.inv3 failed"
  fi
  finish invesalius-examples cranium "$key"
fi

# MRIcron: the ch2better template, every label atlas with its names (.txt) and
# colours (.nii.lut), and the colour tables of lut/.
key="recipe=$recipe"
if ! up_to_date mricron-data mricron "$key"; then
  fetch mricron-data
  templates="$root/usr/share/mricron/templates"
  cp "$templates/ch2better.nii.gz" "$staging/"
  for nii in "$templates"/*.nii.gz; do
    if is_label_atlas "$nii"; then
      cp "$nii" "$staging/"
      for side in "${nii%.gz}.txt" "${nii%.gz}.lut"; do
        if [ -f "$side" ]; then cp "$side" "$staging/"; fi
      done
    fi
  done
  mkdir "$staging/lut"
  find "$root" -path '*/lut/*.lut' -exec cp {} "$staging/lut/" \;
  finish mricron-data mricron "$key"
fi

# pydicom's test files: small CT/MR/RT/secondary-capture DICOMs in many transfer syntaxes.
key="recipe=$recipe"
if ! up_to_date python3-pydicom dicom "$key"; then
  fetch python3-pydicom
  src="$(find "$root" -type d -path '*/pydicom/data/test_files' -print -quit)"
  [ -n "$src" ] || die "pydicom/data/test_files is not in python3-pydicom"
  cp -R "$src" "$staging/test_files"
  finish python3-pydicom dicom "$key"
fi

# scikit-image's sample images: texture exemplars for texture.synthesis, a face photo, and the
# camera image of scikit-image's SSIM reference test (for mgr compare).
skimage_files="brick.png grass.png gravel.png astronaut.png camera.png"
key="recipe=$recipe files=$skimage_files"
if ! up_to_date python3-skimage textures "$key"; then
  fetch python3-skimage
  src="$(find "$root" -type d -path '*/skimage/data' -print -quit)"
  [ -n "$src" ] || die "skimage/data is not in python3-skimage"
  for file in $skimage_files; do
    [ -f "$src/$file" ] || die "$file is not in python3-skimage"
    cp "$src/$file" "$staging/"
  done
  finish python3-skimage textures "$key"
fi

if [ "$did" -eq 0 ]; then say "data in $data is up to date"; fi
say "summary:"
(
  cd "$data"
  grep -E '^(ct|labels):' cranium/convert.log | sed 's/^/  cranium: /' || true
  count() { find "$1" -maxdepth 1 -type f -name "$2" | wc -l; }
  echo "  cranium: ct.nrrd, labels.nrrd, labels.txt (and convert.log, copyright)"
  echo "  mricron: $(count mricron '*.nii.gz') volumes, $(count mricron '*.txt') label lists," \
    "$(count mricron/lut '*.lut') colour tables in lut/"
  echo "  dicom/test_files: $(find dicom/test_files -type f | wc -l) files"
  echo "  textures: $(count textures '*.png') images (brick, grass, gravel: 512 x 512 grey exemplars; astronaut: a 512 x 512 RGB face photo; camera: SSIM's reference image)"
  du -sh cranium mricron dicom textures | sed 's/^/  size: /'
)
