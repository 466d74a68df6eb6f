# A minimal one-limb case: limb-joint point masses (hand-written; see generate.py for the rest).
name: h163_point_mass_on_joint_zero_mass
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
modal:
  modes: 2
  platform: {mass: 10, inertia: [1, 1, 1, 0, 0, 0]}
  point_masses:
    - {name: m, joint: l.S, mass: 0}
