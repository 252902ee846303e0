# IceLattice ridge decks: put the ridge at its hydrostatic level. Shifts all nodes
# vertically, Newton-like, until the buoyancy of fix ice/buoyancy "float" equals the
# weight: dy = (B - W)/(rho_w g Lw), Lw = the length of the ridge at the water line
# (an estimate is enough: each step cuts the error by |1 - true length/Lw|).
# Needs: fix float, variables mnode g rhow Lw.
variable        W equal count(all)*${mnode}*${g}
variable        it loop 10
label           levelloop
run             0 post no
variable        dy equal (f_float[1]-v_W)/(${rhow}*${g}*${Lw})
displace_atoms  all move 0.0 $(v_dy) 0.0 units box
next            it
jump            SELF levelloop
run             0 post no
