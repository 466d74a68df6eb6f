# A generic 6-SPS Gough-Stewart platform, written without any C++: the schema's own example.
name: stewart_6sps
title: Generic 6-SPS Gough-Stewart platform at its home pose
description: |
  Six S-P-S legs between a base hexagon (radius 500 mm, joint pairs at +-15 deg about 0, 120,
  240 deg) and a platform hexagon (radius 300 mm, pairs at +-45 deg), home height 600 mm.
  Each leg is a steel cylinder tube (d 50 / 40 mm, 400 mm long) and a piston rod (d 25 mm, the
  rest of the leg); the actuator between them is a ball-screw drive of 2e7 N/m.
  Expected result: the analytic model (each leg a two-force member: 1/k = L1/EA1 + L2/EA2 + 1/k_act)
  equals the beam FE model exactly when shear is included and the platform is rigid; the six
  idle spins of the S-S legs are suppressed and reported.
notes:
  - "A synthetic case (no paper): geometry chosen to be non-singular with legs inclined about 45 deg."
  - "platform.flexibility is a what-if: a platform of six d 80 mm arms, to show what the rigid-platform assumption of all three models costs."
units: {length: mm, force: N, angle: deg, modulus: GPa}
materials:
  steel: {E: 210, nu: 0.3, density: 7850}
sections:
  cylinder: {shape: tube, d: 50, d_in: 40}
  rod: {shape: circle, d: 25}
  platform_arm: {shape: circle, d: 80}
base:
  points:
    B1: [482.9629, -129.4095, 0]
    B2: [482.9629, 129.4095, 0]
    B3: [-129.4095, 482.9629, 0]
    B4: [-353.5534, 353.5534, 0]
    B5: [-353.5534, -353.5534, 0]
    B6: [-129.4095, -482.9629, 0]
platform:
  reference_point: [0, 0, 0]
  # The models keep the platform rigid; the attribution's platform-flexibility row re-solves the
  # beam model with the platform as six steel arms (d 80 mm) from the centre to the joints.
  flexibility: {model: beam_spider, section: platform_arm, material: steel}
  points:
    A1: [212.1320, -212.1320, 0]
    A2: [212.1320, 212.1320, 0]
    A3: [77.6457, 289.7777, 0]
    A4: [-289.7777, 77.6457, 0]
    A5: [-289.7777, -77.6457, 0]
    A6: [77.6457, -289.7777, 0]
limbs:
  - name: leg1
    base: B1
    platform: A1
    segments:
      - {section: cylinder, material: steel, length: 400}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: S, at: base}
      - {type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}
      - {type: S, at: platform}
  - name: leg2
    base: B2
    platform: A2
    segments:
      - {section: cylinder, material: steel, length: 400}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: S, at: base}
      - {type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}
      - {type: S, at: platform}
  - name: leg3
    base: B3
    platform: A3
    segments:
      - {section: cylinder, material: steel, length: 400}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: S, at: base}
      - {type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}
      - {type: S, at: platform}
  - name: leg4
    base: B4
    platform: A4
    segments:
      - {section: cylinder, material: steel, length: 400}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: S, at: base}
      - {type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}
      - {type: S, at: platform}
  - name: leg5
    base: B5
    platform: A5
    segments:
      - {section: cylinder, material: steel, length: 400}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: S, at: base}
      - {type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}
      - {type: S, at: platform}
  - name: leg6
    base: B6
    platform: A6
    segments:
      - {section: cylinder, material: steel, length: 400}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: S, at: base}
      - {type: P, at: 1, axis: leg, actuated: true, actuator_stiffness: 20000}
      - {type: S, at: platform}
poses:
  - {name: home, x: 0, y: 0, z: 600, alpha: 0, beta: 0, gamma: 0}
loads:
  wrench: [100, 0, -500, 0, 0, 10000]   # N and N*mm (10 N*m about z)
mesh:
  beam_elements_per_segment: 4
# The loaded state (the `loaded:` block, docs/case-format.md; issue #19): a 10 kN payload hanging
# below the reference point plus a 200 N*m moment about x (an overhanging tool), held as a dead
# load. Reading: every leg is compressed (1.6-2.1 kN, the moment shifting the share between the
# legs), so K_t = K + K_G is softened by t/L (I - u u^T) per leg (K_11 by 1.5e-3, K_33 by 3.4e-5)
# and the dead moment makes it non-symmetric (-1/2 [m]x, 100 N*m/rad); the most compressed leg's
# piston rod (d 25 mm) buckles first, at 90.9 times the preload, its pinned-pinned Euler margin.
loaded:
  wrench: [0, 0, -10000, 200000, 0, 0]   # N and N*mm (200 N*m about x)
  following: dead
  buckling_modes: 3
# Natural modes (the `modal:` block, docs/case-format.md). A synthetic case: the platform is ASSUMED to be a steel disc of radius
# 300 mm (the joint circle) and thickness 20 mm, centre of mass at the reference point:
# m = 7850 pi 0.3^2 0.02 = 44.39 kg, Ixx = Iyy = m (3 r^2 + t^2)/12 = 1.0003 kg m^2,
# Izz = m r^2/2 = 1.9976 kg m^2 (file units: kg mm^2). Legs: steel 7850 kg/m^3 (materials).
modal:
  modes: 12
  platform: {mass: 44.39, centre_of_mass: [0, 0, 0], inertia: [1.0003e6, 1.0003e6, 1.9976e6, 0, 0, 0]}
  source: "assumed: steel disc r 300 mm, t 20 mm (synthetic case); steel legs 7850 kg/m^3"
analytic:
  model: generic
  params: {shear: 1}
checks:
  - name: beam_K11_equals_analytic
    model: beam
    quantity: "K[1,1]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "S-P-S legs are two-force members; with a rigid platform the screw model (axial series compliance incl. the actuator) is the exact beam solution, so they agree to round-off of the condensed 6x6 (measured at most 2.3e-14 over these checks)"
  - name: beam_K33_equals_analytic
    model: beam
    quantity: "K[3,3]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "S-P-S legs are two-force members; with a rigid platform the screw model (axial series compliance incl. the actuator) is the exact beam solution, so they agree to round-off of the condensed 6x6 (measured at most 2.3e-14 over these checks)"
  - name: beam_K66_equals_analytic
    model: beam
    quantity: "K[6,6]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "S-P-S legs are two-force members; with a rigid platform the screw model (axial series compliance incl. the actuator) is the exact beam solution, so they agree to round-off of the condensed 6x6 (measured at most 2.3e-14 over these checks)"
  - name: beam_K15_equals_analytic
    model: beam
    quantity: "K[1,5]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "S-P-S legs are two-force members; with a rigid platform the screw model (axial series compliance incl. the actuator) is the exact beam solution, so they agree to round-off of the condensed 6x6 (measured at most 2.3e-14 over these checks)"
  - name: beam_invC11_equals_analytic
    model: beam
    quantity: "1/C[1,1]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "S-P-S legs are two-force members; with a rigid platform the screw model (axial series compliance incl. the actuator) is the exact beam solution, so they agree to round-off of the condensed 6x6 (measured at most 2.3e-14 over these checks)"
  - name: beam_deflection_z_equals_analytic
    model: beam
    quantity: "d[3]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "same exactness argument as for K; the deflection is C times the case wrench (measured 1.1e-14)"
