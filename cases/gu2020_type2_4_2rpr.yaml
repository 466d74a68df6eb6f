# Gu, Xie & Wu 2020: planar parallel part of a hybrid model support mechanism, type II.
name: gu2020_type2_4_2rpr
title: Gu 2020 type II 4-(2RPR) at the trajectory pose t = 1 (x = 0, y = -1.3377 m)
citation: "Gu, Xie, Wu 2020, Spatial stiffness analysis of the planar parallel part for a hybrid model support mechanism; papers/gu2020_planar-4-2PRR-vs-4-2RPR.txt"
description: |
  Four kinematic chains of two R-P-R driving chains each: the hydraulic cylinder is the leg,
  pinned to the base and to the platform; barrel (tube r 32/25 mm) and piston rod (r 14 mm) are
  two segments with the oil column as the actuator spring between them; all R axes along z.
  Expected result (paper claim): type II deforms more than type I except in y.
notes:
  - "The base and platform geometry is only in the paper's figures; this case uses the reconstruction documented in analytic/gu2020.hpp (home P = (0, -1.3), platform hinges at x = -0.30, -0.15, 0.15, 0.30 m, type I rails through C_x - B_x = -0.20, +0.12, -0.12, +0.20 m, type II base pivots on the type I leg lines at the cylinder's mid-stroke pin-to-pin length 0.753 m)."
  - "Trajectory eq 39 at t = 1: x = -0.15 + 0.15 t = 0, y = 1.338 sin(0.3957 t - 1.9897) = -1.3377 m, theta = 0."
  - "The two driving chains of each kinematic chain are coincident (stack half-spacing 0, the paper's planar vectors): two identical limbs per chain."
  - "Hydraulic cylinder (App. A, Table A1 with the SI reading of analytic/hydraulic.hpp): k_a = 1.18995e7 N/m at mid-stroke (piston travel 0.177 m), of which the oil columns alone are 1.2706e7 N/m (k_a with the rod 2.775e8 and barrel 5.777e8 N/m removed in series)."
  - "Guideway THK SGR20A (App. B): k_tx = k_tz read as 2.02e3 N/um = 2.02e9 N/m (2.02e3 N/m as printed is softer than rubber), k_tax = k_taz = 8.5e5, k_tay = 3.26e5 N*m/rad."
  - "Gravity (eq 36) is not applied: the unit wrench of the paper is the load; the platform mass is listed for completeness only."
  - "Type II segments: barrel 0.506 m from the base pin (cap offset 0.05 + L1 + L + l_BC), rod the rest (0.247 m at home), as in analytic/gu2020.hpp."
units: {length: m, force: N, angle: rad, modulus: Pa}
materials:
  steel: {E: 2.1e11, nu: 0.3, density: 7850}
sections:
  barrel: {shape: tube, d: 0.064, d_in: 0.0499874}
  rod: {shape: circle, d: 0.028}
base:
  points:
    C1: [-0.684184, -0.65238, 0]
    C2: [0.0539729, -0.575152, 0]
    C3: [-0.0374689, -0.57071, 0]
    C4: [0.6765, -0.647883, 0]
platform:
  reference_point: [0, 0, 0]
  points:
    b1: [-0.3, 0, 0]
    b2: [-0.15, 0, 0]
    b3: [0.15, 0, 0]
    b4: [0.3, 0, 0]
limbs:
  - name: chain1a
    base: C1
    platform: b1
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain1b
    base: C1
    platform: b1
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain2a
    base: C2
    platform: b2
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain2b
    base: C2
    platform: b2
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain3a
    base: C3
    platform: b3
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain3b
    base: C3
    platform: b3
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain4a
    base: C4
    platform: b4
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain4b
    base: C4
    platform: b4
    segments:
      - {section: barrel, material: steel, length: 0.506}
      - {section: rod, material: steel, length: rest}
    joints:
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: P, name: oil, at: 1, axis: leg, actuated: true, actuator_stiffness: 1.2706e7}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
poses:
  - {name: t1, x: 0, y: -1.3377, gamma: 0, guess: [0, -1.3377, 0, 0, 0, 0]}
loads:
  wrench: [1, 1, 1, 1, 1, 1]
mesh:
  beam_elements_per_segment: 8
analytic: {model: generic, paper_method: gu2020}
sweep:
  - name: fig9_10_gravity_deflection
    title: "Gu 2020 Figs 9-10: the six deflections of type II over x in (-0.17, 0.17) m, y in (-1.4, -1.2) m, under the platform's weight (the type I case's grid)"
    grid:
      x: [-0.17, 0.17, 9]
      y: [-1.4, -1.2, 5]
    # Only the platform's weight (m_M = 284 kg, Table A3) at P, as in the type I case.
    loads:
      gravity: [0, -9.8, 0]
      platform_mass: 284
checks:
  - name: beam_k_y_equals_analytic
    model: beam
    quantity: "K[2,2]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "in-plane y stiffness is carried by the actuation lines (axial compliance, identical in both models; shear does not enter): the models agree to round-off, measured 2.4e-14"
  - name: beam_planar_deflection_equals_analytic
    model: beam
    quantity: "d[1]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "the x deflection under the unit wrench is carried by rows in which the legs work axially, so link shear does not enter and the models agree to round-off of the condensed 6x6 (measured 3.8e-12)"
