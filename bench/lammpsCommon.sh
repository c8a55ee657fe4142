# Shared by the LAMMPS comparisons in bench/ (sourced, not run).
#   needLammps NAME            installs Debian's lammps when missing (root), else says how
#   lammpsStateFromDemShear PHI GAMMADOTHAT [demShear run flags]
#                              demShear's grown packing (N = 2000) as LAMMPS's data.lmp
#                              (atom_style sphere, density 1) in the current folder;
#                              sets L, the box edge, and dt, the time step of that run
#   lammpsHeader PAIRLINES DT GAMMADOTHAT
#                              the input common to every run: units, the data, the pair
#                              lines, skin 0.3 checked every step, the affine start, nve/sphere,
#                              and fix deform remap v with the +-0.5 flip

needLammps() {
    command -v lmp >/dev/null && return 0
    if [ "$(id -u)" -eq 0 ]; then
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends lammps >/dev/null
    else
        echo "$1: needs LAMMPS: sudo apt-get install lammps" >&2; exit 1
    fi
}

lammpsStateFromDemShear() {
    # a packing grown and sheared by 1e-4: sampled every 1e-5 (the run refuses
    # fewer than 10 samples in its averages)
    printf '[run]\nsampleStrain = 1e-5\n' > init.toml
    demShear run --quiet --config init.toml --particles 2000 --phi "$1" --gamma-dot-hat "$2" \
        --strain 1e-4 --transient-strain 0 --output init --overwrite "${@:3}" > /dev/null
    awk 'NR==1{n=$1} NR==2{match($0,/Lattice="[^"]*"/); split(substr($0,RSTART+9,RLENGTH-10),L," ");
          print "demShear initial state\n\n" n " atoms\n2 atom types\n\n0 " L[1] " xlo xhi\n0 " L[5] " ylo yhi\n0 " L[9] " zlo zhi\n0 0 0 xy xz yz\n\nAtoms # sphere\n"}
         NR>2{t=($1=="L")?2:1; printf "%d %d %.10g 1 %s %s %s\n", NR-2, t, 2*$8, $2, $3, $4}' \
        init/final.xyz > data.lmp
    L=$(awk 'NR==2{match($0,/Lattice="[^"]*"/); split(substr($0,RSTART+9,RLENGTH-10),L," "); print L[5]}' init/final.xyz)
    dt=$(python3 -c 'import json; print(json.load(open("init/summary.json"))["timeStep"])')
}

lammpsHeader() {
    cat <<EOF2
units lj
atom_style sphere
boundary p p p
newton off
comm_modify vel yes
read_data data.lmp
# density 1: m = pi d^3/6, as in demShear
$1
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
velocity all ramp vx $(awk -v l="$L" -v g="$3" 'BEGIN{print -0.5*g*l}') $(awk -v l="$L" -v g="$3" 'BEGIN{print 0.5*g*l}') y 0 $L sum no
fix 1 all nve/sphere
fix 2 all deform 1 xy erate $3 remap v flip yes
timestep $2
EOF2
}
