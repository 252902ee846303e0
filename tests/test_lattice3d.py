"""3-D lattice: a periodic block of face-centred cubic nodes (LAMMPS's lattice fcc,
cubic lattice constant A) with ice/brittle springs k between nearest neighbours
(A/sqrt(2) apart). Small homogeneous strains of the box, each followed by an energy minimization at
fixed box (the nodes relax where the lattice is not centro-symmetric), give the elastic constants
against the analytic ones of nearest-neighbour central springs:
C11 = 2k/A, C12 = C44 = k/A (so along [100] E = 4k/(3A), nu = 1/3), within 3 %
(the issue's target; they agree to rounding). The same block with every node moved by
+-0.15 of the neighbour distance (the paper's irregular lattice in three directions)
is measured and printed beside them.
"""
import math
import re
from icetest import check, finish, run, workdir

wd = workdir("lattice3d")
A, K, EPS = 1.0, 1.0e9, 1.0e-5
DECK = """
units si
dimension 3
boundary p p p
atom_style bond
atom_modify map array
lattice fcc ${A}
region box prism 0 6 0 6 0 6 0 0 0 units lattice
create_box 1 box bond/types 1 extra/bond/per/atom 12 extra/special/per/atom 40
create_atoms 1 box
mass 1 788.0
pair_style zero $(1.2*v_A)
pair_coeff * *
create_bonds many all all 1 $(0.9*v_A/sqrt(2)) $(1.1*v_A/sqrt(2))
pair_style none
comm_modify cutoff $(2.0*v_A)
displace_atoms all random $(v_jit*v_A/sqrt(2)) $(v_jit*v_A/sqrt(2)) $(v_jit*v_A/sqrt(2)) 4871 units box
bond_style ice/brittle
bond_coeff 1 ${K} 0.0 inf
compute p all pressure NULL bond
thermo_style custom step c_p[1] c_p[2] c_p[3] c_p[4]
thermo_modify format float %.15g
run 0
variable nb equal bonds
variable vol equal vol
print "BONDS $(v_nb) VOL $(v_vol:%.15g)"
change_box all x scale $(1.0+v_eps) remap
minimize 0.0 1.0e-20 2000 20000
run 0
print "UNI $(c_p[1]:%.15g) $(c_p[2]:%.15g) $(c_p[3]:%.15g)"
change_box all x scale $(1.0/(1.0+v_eps)) remap
change_box all xy final $(v_eps*ly) remap
minimize 0.0 1.0e-20 2000 20000
run 0
print "SHEAR $(c_p[4]:%.15g)"
"""
res = {}
for jit in (0.0, 0.15):
    _, out = run(DECK, wd, dict(A=A, K=K, eps=EPS, jit=jit))
    uni = list(map(float, re.search(r"^UNI (\S+) (\S+) (\S+)", out, re.M).groups()))
    shear = float(re.search(r"^SHEAR (\S+)", out, re.M).group(1))
    nb = re.search(r"^BONDS (\S+)", out, re.M).group(1)
    # pressure is compression positive: stress = -p
    c11, c12, c13 = (-u / EPS for u in uni)
    c44 = -shear / EPS
    res[jit] = (c11, c12, c13, c44)
    print(f"jitter {jit}: {nb} bonds; C11 = {c11:.6e}, C12 = {c12:.6e}, C13 = {c13:.6e}, C44 = {c44:.6e} Pa "
          f"(analytic regular: C11 = {2*K/A:.6e}, C12 = C44 = {K/A:.6e})")
c11, c12, c13, c44 = res[0.0]
check(abs(c11 / (2 * K / A) - 1) < 0.03, f"C11 = {c11:.5e} Pa within 3 % of 2k/A = {2*K/A:.5e} ({100*(c11/(2*K/A)-1):+.3f} %)")
check(abs(c12 / (K / A) - 1) < 0.03 and abs(c13 / (K / A) - 1) < 0.03, f"C12 = {c12:.5e}, C13 = {c13:.5e} Pa within 3 % of k/A")
check(abs(c44 / (K / A) - 1) < 0.03, f"C44 = {c44:.5e} Pa within 3 % of k/A ({100*(c44/(K/A)-1):+.3f} %)")
E100 = c11 - 2 * c12 * c12 / (c11 + c12)
nu = c12 / (c11 + c12)
check(abs(E100 / (4 * K / (3 * A)) - 1) < 0.03 and abs(nu - 1 / 3) < 0.01, f"[100]: E = {E100:.5e} Pa (4k/(3A) = {4*K/(3*A):.5e}), nu = {nu:.4f} (1/3)")
j = res[0.15]
print(f"irregular (jitter +-0.15): C11 {j[0]/c11:.3f}, C12 {j[1]/c12:.3f}, C44 {j[3]/c44:.3f} of the regular lattice's")
check(0.5 < j[0] / c11 < 1.0, f"the irregular lattice, relaxed, is softer: C11 = {j[0]/c11:.3f} of the regular one's")
finish()
