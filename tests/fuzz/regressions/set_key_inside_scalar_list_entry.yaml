# Fuzz seed: a list of projectiles, a normal size nname: and block styles.
#set projectile[0].x=0.3
#ox {widend: .5, height: 0.8}
bed:
  size:
    kind: normal
    min: 1e5e-4
a normal size nname: and block styles.
#set projectile[0].x=0.3
#ox {widend: .5, height: 0.8  count: 499
projectile:
  - diam!!int 1e-2
