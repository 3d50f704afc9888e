#!/usr/bin/env bash
# `debond export` writes a run's state as particles.csv and bonds.csv, never
# over an existing file; specimen.kind = "csv" reads them back under the same
# materials and bond rules into the same specimen (the re-export of the
# imported specimen is the same text); a bad list is refused at its own file
# and line, exit 2, with no run folder made.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap "rm -rf $tmp" EXIT
fail=0
cat > "$tmp/packed.toml" <<'TOML'
name = "packed"
include = ["MATERIALS/epoxy.toml"]
[world]
gravity = [0, "-1e6 m/s^2"]
[[group]]
name = "matrix"
material = "epoxy"
[specimen]
kind = "random"
region = { shape = "rectangle", min = [0, 0], max = ["30 um", "20 um"] }
[stop]
steps = 20
TOML
sed -i "s#MATERIALS#$root/scenarios/materials#" "$tmp/packed.toml"
"$debond" --threads 1 run "$tmp/packed.toml" -o "$tmp/a" > "$tmp/a.log" 2>&1 || { cat "$tmp/a.log"; echo "packing run failed"; exit 1; }
[ -f "$tmp/a/final.dbw" ] || { echo "the run left no final.dbw"; ls "$tmp/a"; exit 1; }

# Export the end state.
"$debond" export "$tmp/a" --format csv -o "$tmp/x" > "$tmp/x.log" 2>&1 || { cat "$tmp/x.log"; echo "export failed"; exit 1; }
grep -q "final.dbw" "$tmp/x.log" || { cat "$tmp/x.log"; echo "export did not read final.dbw"; fail=1; }
[ "$(head -1 "$tmp/x/particles.csv")" = "x,y,radius,group,tag,vx,vy,spin" ] || { echo "particles.csv header"; fail=1; }
[ "$(head -1 "$tmp/x/bonds.csv")" = "tag_i,tag_j,kind,model,state,kn,ks,k_rot,fn_c,fs_c,moment_arm,tan_phi,up_max" ] || { echo "bonds.csv header"; fail=1; }
[ "$(wc -l < "$tmp/x/bonds.csv")" -gt 100 ] || { echo "bonds.csv has too few bonds"; fail=1; }
grep -Eq ",matrix,softening_bond,intact,[0-9.e+-]+,[0-9.e+-]+,,[0-9.e+-]+,[0-9.e+-]+,,,[0-9.e+-]+$" "$tmp/x/bonds.csv" || { echo "bonds.csv rows"; fail=1; }

# Never over an existing file: exit 2 with the path, the files unchanged.
before=$(md5sum "$tmp/x/particles.csv" "$tmp/x/bonds.csv")
echo "x,y" > "$tmp/x/keep.csv"
"$debond" export "$tmp/a" --format csv -o "$tmp/x" > "$tmp/x2.log" 2>&1; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "$tmp/x/particles.csv exists" "$tmp/x2.log"; then
  echo "second export: exit $rc (expected 2, naming particles.csv)"; cat "$tmp/x2.log"; fail=1
fi
[ "$before" = "$(md5sum "$tmp/x/particles.csv" "$tmp/x/bonds.csv")" ] || { echo "export overwrote a file"; fail=1; }
rm "$tmp/x/particles.csv"
"$debond" export "$tmp/a" --format csv -o "$tmp/x" > "$tmp/x3.log" 2>&1; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "$tmp/x/bonds.csv exists" "$tmp/x3.log" || [ -e "$tmp/x/particles.csv" ]; then
  echo "export beside an existing bonds.csv: exit $rc (expected 2, nothing written)"; cat "$tmp/x3.log"; fail=1
fi
"$debond" export "$tmp/a" --format csv -o "$tmp/y" > /dev/null 2>&1 || { echo "export to a new folder failed"; fail=1; }
"$debond" export "$tmp/x" --format csv > "$tmp/x4.log" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "no checkpoint.dbw, final.dbw or specimen.dbw" "$tmp/x4.log" || { echo "export of a folder that is no run: exit $rc"; cat "$tmp/x4.log"; fail=1; }
"$debond" export "$tmp/a" --format lammps -o "$tmp/z" > /dev/null 2>&1 || { echo "export --format lammps failed"; fail=1; }
grep -q "^Atoms # bpm/sphere$" "$tmp/z/specimen.data" || { echo "specimen.data has no bpm/sphere Atoms"; fail=1; }
# The densities written are the material's, whatever density scaling the run used.
"$debond" --threads 1 run "$tmp/packed.toml" -o "$tmp/s" --set world.density_scale=100 > /dev/null 2>&1 || { echo "scaled run failed"; fail=1; }
"$debond" export "$tmp/s" --format lammps -o "$tmp/zs" > /dev/null 2>&1 || { echo "export of the scaled run failed"; fail=1; }
awk '/^Atoms/{a=1;next} /^(Velocities|Bonds)/{a=0} a&&NF>=8{d=$5; if (d<1199.999||d>1200.001) bad++; n++} END{exit !(n>0 && bad==0)}' "$tmp/zs/specimen.data" \
  || { echo "the scaled run's export does not give epoxy's 1200 kg/m^3"; grep -A3 "^Atoms" "$tmp/zs/specimen.data"; fail=1; }
"$debond" export "$tmp/a" --format lammps -o "$tmp/z" > "$tmp/z2.log" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "specimen.data exists" "$tmp/z2.log" || { echo "second lammps export: exit $rc (expected 2)"; fail=1; }
"$debond" export "$tmp/a" --format xyz -o "$tmp/v" > /dev/null 2>&1; rc=$?
[ "$rc" -ne 0 ] && [ ! -e "$tmp/v" ] || { echo "export --format xyz: exit $rc (expected a refusal)"; fail=1; }

# Import under the same materials and bond rules.
cat > "$tmp/y/imported.toml" <<'TOML'
name = "imported"
include = ["MATERIALS/epoxy.toml"]
[world]
gravity = [0, "-1e6 m/s^2"]
[[group]]
name = "matrix"
material = "epoxy"
[specimen]
kind = "csv"
particles = "particles.csv"
bonds = "bonds.csv"
[stop]
steps = 2
TOML
sed -i "s#MATERIALS#$root/scenarios/materials#" "$tmp/y/imported.toml"
"$debond" --threads 1 run "$tmp/y/imported.toml" -o "$tmp/b" > "$tmp/b.log" 2>&1 || { cat "$tmp/b.log"; echo "import run failed"; exit 1; }
# The imported specimen, before its steps, is the exported one.
rm "$tmp/b/final.dbw"
"$debond" export "$tmp/b" --format csv -o "$tmp/w" > "$tmp/w.log" 2>&1 || { cat "$tmp/w.log"; echo "re-export failed"; exit 1; }
grep -q "specimen.dbw" "$tmp/w.log" || { echo "re-export did not read specimen.dbw"; fail=1; }
cmp -s "$tmp/y/particles.csv" "$tmp/w/particles.csv" || { echo "re-exported particles differ:"; diff "$tmp/y/particles.csv" "$tmp/w/particles.csv" | head -5; fail=1; }
cut -d, -f1-4,6- "$tmp/y/bonds.csv" > "$tmp/y.bonds"; cut -d, -f1-4,6- "$tmp/w/bonds.csv" > "$tmp/w.bonds"
cmp -s "$tmp/y.bonds" "$tmp/w.bonds" || { echo "re-exported bonds differ:"; diff "$tmp/y.bonds" "$tmp/w.bonds" | head -5; fail=1; }

# A bad list: its own file and line in the message, exit 2, no run folder.
{ echo "# from another code"; echo "x,y,radius,group"; echo "0,0,1e-6,matrix"; echo "3e-6,zero,1e-6,matrix"; } > "$tmp/y/bad.csv"
sed 's#"particles.csv"#"bad.csv"#; /^bonds = /d' "$tmp/y/imported.toml" > "$tmp/y/bad.toml"
"$debond" --threads 1 run "$tmp/y/bad.toml" -o "$tmp/c" > "$tmp/c.log" 2>&1; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "$tmp/y/bad.csv:4: column 'y': 'zero' is not a number" "$tmp/c.log" || [ -e "$tmp/c" ]; then
  echo "bad particle list: exit $rc (expected 2 with bad.csv:4, no run folder)"; cat "$tmp/c.log"; fail=1
fi
"$debond" check "$tmp/y/bad.toml" > "$tmp/c2.log" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "bad.csv:4: column 'y'" "$tmp/c2.log" || { echo "check of the bad list: exit $rc"; cat "$tmp/c2.log"; fail=1; }
[ "$fail" -eq 0 ] && echo "export and import: fine"
exit "$fail"
