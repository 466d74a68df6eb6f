# A minimal one-limb case with a loaded: block (the loaded block's refusals).
name: h_load_buckling_modes_fraction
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
    joints:
      - {type: S, at: base}
      - {type: S, at: platform}
poses: [{name: p, x: 0, y: 0, z: 1}]
loaded:
  wrench: [0, 0, -100, 0, 0, 0]
  buckling_modes: 2.5
