# A minimal one-limb case (a new block's mistakes; see generate.py for the rest of the corpus).
name: sweep_grid_too_many_points
units: {length: m, force: N, angle: rad, modulus: Pa}
materials: {s: {E: 2.0e11, nu: 0.3, density: 7850}}
sections: {c: {shape: circle, d: 0.02}}
base: {points: {A: [0, 0, 0]}}
platform: {points: {a: [0, 0, 1]}}
limbs:
  - name: l
    base: A
    platform: a
    segments: [{section: c, material: s, length: rest}]
    joints: [{type: S, at: base}]
poses: [{name: p, x: 0, y: 0, z: 1}]
sweep:
  - name: s
    grid:
      x: [-0.1, 0.1, 1000]
      y: [-0.1, 0.1, 1000]
