# Gu, Xie & Wu 2020: planar parallel part of a hybrid model support mechanism, type I.
name: gu2020_type1_4_2prr
title: Gu 2020 type I 4-(2PRR) at the trajectory pose t = 1 (x = 0, y = -1.3377 m)
citation: "J. Gu, Z. Xie, X. Wu, Spatial Stiffness Analysis of the Planar Parallel Part for a Hybrid Model Support Mechanism, Applied Sciences (MDPI), 2020 (published 11 September 2020): the type I 4-(2PRR) mechanism, stiffness model eqs 14-38, trajectory eq 39, indices eqs 40-43, parameters Tables A1-A3"
description: |
  Four kinematic chains of two P-R-R driving chains each: a hydraulic cylinder drives a slider
  along a vertical rail (roller guideway), a solid round steel leg of fixed length L0 (Table A3)
  joins the slider hinge to the platform hinge; all R axes along z (normal to the plane).
  Expected result (paper claim): type I deforms less than type II in every direction except y.
notes:
  - "The base and platform geometry is only in the paper's figures; this case uses the reconstruction documented in analytic/gu2020.hpp (home P = (0, -1.3), platform hinges at x = -0.30, -0.15, 0.15, 0.30 m, type I rails through C_x - B_x = -0.20, +0.12, -0.12, +0.20 m, type II base pivots on the type I leg lines at the cylinder's mid-stroke pin-to-pin length 0.753 m)."
  - "Trajectory eq 39 at t = 1: x = -0.15 + 0.15 t = 0, y = 1.338 sin(0.3957 t - 1.9897) = -1.3377 m, theta = 0."
  - "The two driving chains of each kinematic chain are coincident (stack half-spacing 0, the paper's planar vectors): two identical limbs per chain."
  - "Figs 11-13 (sweep fig11_13_cylinder_range): the x axis, 'range of the hydraulic cylinder', is read as its stroke L = 0.30-0.60 m (Table A1 prints L = 0.38 m; the OCR'd figure axis is not legible); every actuated P joint is then the cylinder of the hydraulic: block (actuators: hydraulic), its k_a evaluated at each pose's piston travel (mid-stroke at the home pose (0, -1.3)). The case's own pose t1 and the Figs 9-10 sweep keep the mid-stroke constant: with k_a(x) at every pose the Figs 9-10 map changes (8 of its 45 type I points need piston travel outside the 0.38 m stroke, and its pinned checks move), not redone here."
  - "Hydraulic cylinder (App. A, Table A1 with the SI reading of analytic/hydraulic.hpp): k_a = 1.18995e7 N/m at mid-stroke (piston travel 0.177 m), of which the oil columns alone are 1.2706e7 N/m (k_a with the rod 2.775e8 and barrel 5.777e8 N/m removed in series)."
  - "Guideway THK SGR20A (App. B): k_tx = k_tz read as 2.02e3 N/um = 2.02e9 N/m (2.02e3 N/m as printed is softer than rubber), k_tax = k_taz = 8.5e5, k_tay = 3.26e5 N*m/rad."
  - "Gravity (eq 36) is not applied: the unit wrench of the paper is the load; the platform mass is listed for completeness only."
  - "Type I legs: solid steel rounds of radius 17 mm, inferred from the leg masses (analytic/gu2020.hpp)."
units: {length: m, force: N, angle: rad, modulus: Pa}
materials:
  steel: {E: 2.1e11, nu: 0.3, density: 7850}
sections:
  leg: {shape: circle, d: 0.034}
base:
  points:
    C1: [-0.5, -1.3, 0]
    C2: [-0.03, -1.3, 0]
    C3: [0.03, -1.3, 0]
    C4: [0.5, -1.3, 0]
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
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.392}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain1b
    base: C1
    platform: b1
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.392}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain2a
    base: C2
    platform: b2
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.443}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain2b
    base: C2
    platform: b2
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.443}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain3a
    base: C3
    platform: b3
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.482}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain3b
    base: C3
    platform: b3
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.482}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain4a
    base: C4
    platform: b4
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.4}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
  - name: chain4b
    base: C4
    platform: b4
    rail: {axis: [0, 1, 0], sign: 1}
    segments: [{section: leg, material: steel, length: 0.4}]
    joints:
      - {type: P, name: slider, at: base, axis: [0, 1, 0], actuated: true, actuator_stiffness: 1.18995e7,
         springs: {tx: 2.02e9, ty: 2.02e9, rx: 8.5e5, ry: 8.5e5, rz: 3.26e5}}
      - {type: R, name: Rc, at: base, axis: [0, 0, 1]}
      - {type: R, name: Rb, at: platform, axis: [0, 0, 1]}
hydraulic:
  # Gu 2020 App. A, Table A1, in the case's units (SI) with the readings of analytic/hydraulic.hpp:
  # E printed 2.1e5 N/m^2 read as N/mm^2; A_AB, A_BC printed 0.6154 and 1.9625 "m" read as 1e-3 m^2
  # (the 14 mm rod and the 25 mm piston radius); b read as the barrel's outer radius. Used by the
  # paper's method at every pose, and by the joints in the sweeps that say actuators: hydraulic
  # (the case's own pose keeps the mid-stroke constant of its joints).
  E: 2.1e11
  R: 0.014
  A_AB: 6.154e-4
  A_BC: 1.9625e-3
  l_AB: 0.450
  l_BC: 0.05
  L1: 0.026
  L: 0.38
  V1L: 1.9e-4
  V2L: 1.0e-4
  beta_e: 1.8e9
  A1: 1.96e-3
  A2: 2.8e-4
  b: 0.032
  rod_segments: series
  # The "range of the hydraulic cylinder" of Figs 11-13, read as its stroke L (the design sweeps
  # below set it; the rod is lengthened with it so its overhang l_AB - L = 0.07 m is kept).
  stroke: 0.38
  # Type I: the legs do not model the cylinder, so the joint's spring is the whole cylinder
  # (rod, barrel and oil in series, eq A1); the slider moving up its rail retracts the piston.
  spring: cylinder
  mid_stroke_pose: {x: 0, y: -1.3, gamma: 0}
  piston_travel_sign: -1
poses:
  - {name: t1, x: 0, y: -1.3377, gamma: 0, guess: [0, -1.3377, 0, 0, 0, 0]}
loads:
  wrench: [1, 1, 1, 1, 1, 1]
mesh:
  beam_elements_per_segment: 8
analytic: {model: generic, paper_method: gu2020}
sweep:
  - name: fig9_10_gravity_deflection
    title: "Gu 2020 Figs 9-10: the six deflections of type I over x in (-0.17, 0.17) m, y in (-1.4, -1.2) m, under the platform's weight"
    grid:
      x: [-0.17, 0.17, 9]
      y: [-1.4, -1.2, 5]
    # Only the platform's weight (m_M = 284 kg, Table A3) at P: stiffx loads the platform, so the
    # sliders' and legs' weights of eq 36 are not applied (the maps are of the platform load).
    loads:
      gravity: [0, -9.8, 0]
      platform_mass: 284
    checks:
      - name: fig9_d_x_symmetric_about_x
        kind: symmetric
        axis: x
        model: beam
        quantity: "|dt|"
        claim: "Gu 2020 Section 6: the linear deformation is symmetric about x = 0"
        expect_deviation: [0.06, 0.07]
        why: "KNOWN CONTRADICTION, measured 6.44% (largest at x = +-0.17 m, y = -1.4 m): the case's geometry (the reconstruction of analytic/gu2020.hpp with Table A3's leg lengths, 0.392 and 0.443 m on the left against 0.482 and 0.4 m on the right) is not mirror symmetric, so |dt| at x and -x differ; the paper's figures may come from a symmetric layout. Band +-0.5 points"
      - name: fig9_max_deflection_at_the_boundary
        kind: extreme_at
        extreme: max
        at: {x: -0.17, y: -1.3}
        model: beam
        quantity: "|dt|"
        claim: "Gu 2020 Section 6: the maximum deformation lies at the boundary of the workspace"
        expect_deviation: [0.04, 0.045]
        why: "KNOWN CONTRADICTION (by one grid step): stiffx's largest |dt| = 8.63e-5 m lies at x = -0.1275 m, y = -1.3 m, one step (0.0425 m) inside the boundary x = -0.17 m; the statistic is its distance to (-0.17, -1.3). A finer grid may move it; the band fails if it reaches the boundary"
      - name: fig9_min_deflection_near_x0
        kind: extreme_at
        extreme: min
        at: {x: 0, y: -1.3}
        model: beam
        quantity: "|dt|"
        claim: "Gu 2020 Section 6: the minimum deformation lies near x = 0"
        tolerance: 0.101
        why: "the claim fixes x only: every y of the grid lies within 0.1 m of (0, -1.3) and one x step is 0.0425 m, so 0.101 passes a minimum at x = 0 and any y; measured 0.05 (the minimum 3.02e-5 m at x = 0, y = -1.35 m)"
      - name: deviation_beam_vs_exact_d_y
        kind: max_deviation
        model: beam
        quantity: "d[2]"
        reference: {model: analytic}
        claim: "the exact screw model against beam FE over the sub-workspace"
        tolerance: 1.0e-9
        why: "d_y of this planar mechanism is carried by the actuators, guideways and the legs' axial stiffness, the same mechanics in both models (the single-pose check beam_planar_deflection_equals_analytic holds it at 1e-8); measured 4.8e-13 over the map"
      - name: type_I_translation_less_affected_than_type_II
        kind: less_than_other
        other: {case: gu2020_type2_4_2rpr.yaml, sweep: fig9_10_gravity_deflection}
        model: beam
        quantity: "|dt|"
        claim: "Gu 2020 Section 6: type I is less affected (deforms less) than type II"
        expect_deviation: [1.6, 1.8]
        why: "KNOWN CONTRADICTION over the map under the platform's weight: type I's |dt| exceeds type II's at 40 of the 45 points (ratio 0.84-1.70), most at x = 0.1275 m, y = -1.2 m (8.60e-5 against 5.06e-5 m), by the beam FE on the case files' reconstructed geometry (the single-pose compare block finds the x deflection under the unit wrench contradicted too). Band +-6%"
      - name: type_I_rotation_less_affected_than_type_II
        kind: less_than_other
        other: {case: gu2020_type2_4_2rpr.yaml, sweep: fig9_10_gravity_deflection}
        model: beam
        quantity: "|dr|"
        claim: "Gu 2020 Section 6: type I is less affected (deforms less) than type II"
        expect_deviation: [30, 40]
        why: "KNOWN CONTRADICTION: type I's platform rotation under the weight exceeds type II's at all 45 points (ratio 1.17-34.7); the largest ratio is at x = 0, y = -1.4 m where type II barely rotates (2.1e-8 rad against 7.2e-7 rad), so the band is wide: it fails if the worst ratio leaves [30, 40], e.g. if type I stops rotating more than type II there"
  - name: fig11_13_cylinder_range
    title: "Gu 2020 Figs 11-13: ASI, CSI (eqs 41-42), TLSI, TASI (eq 44) and KSI (eq 45) along the trajectory of eq 39 against the hydraulic cylinder's range, read as its stroke L = 0.30-0.60 m, with their RVR (eq 43)"
    # The x axis of Figs 11-13 is not legible in the OCR text: the band spans Table A1's
    # L = 0.38 m, as analytic/gu2020_study's default_stroke_sweep (16 strokes). Every actuated
    # P joint is the cylinder here, its k_a evaluated at each pose's piston travel.
    actuators: hydraulic
    design:
      hydraulic: stroke
      range: [0.30, 0.60, 16]
      unit: m
    # Eq 39: x(t) = -0.15 + 0.15 t, y(t) = 1.338 sin(0.3957 t - 1.9897), theta = 0, t in [0, 2];
    # ASI and CSI are path averages over it (eqs 41-42), by the trapezoidal rule in arc length.
    trajectory:
      t: [0, 2, 21]
      x: {offset: -0.15, slope: 0.15}
      y: {amplitude: 1.338, frequency: 0.3957, phase: -1.9897}
    checks:
      - name: rvr_asi_paper_method
        kind: rvr
        model: paper_method
        quantity: path_asi
        paper: 23.5
        claim: "Gu 2020 Section 6: type I RVR of ASI is 23.5% over the cylinder range"
        expect_deviation: [1.303, 1.33]
        why: "KNOWN CONTRADICTION: the paper's method (analytic/gu2020 eqs 14-38 on the case's layout) gives RVR(ASI) = 54.44% over L = 0.30-0.60 m (statistic |RVR - 23.5| / 23.5 = 1.3165). Type I's layout does not depend on the stroke (rails and legs), so the case and analytic/gu2020_study agree (54.43% at 41 samples, readings 54.4%); the cause of the gap is not isolated (the layout is a reconstruction, gu2020.hpp). Band +-1% of the statistic: a regression pin on a deterministic computation (21 trajectory samples move the RVR by < 0.05 points from 41)"
      - name: rvr_asi_analytic
        kind: rvr
        model: analytic
        quantity: path_asi
        paper: 23.5
        claim: "Gu 2020 Section 6: type I RVR of ASI is 23.5% over the cylinder range"
        expect_deviation: [1.267, 1.293]
        why: "KNOWN CONTRADICTION: the exact screw model of the case gives RVR(ASI) = 53.58% over L = 0.30-0.60 m (statistic |RVR - 23.5| / 23.5 = 1.2798). Type I's layout does not depend on the stroke (rails and legs), so the case and analytic/gu2020_study agree (54.43% at 41 samples, readings 54.4%); the cause of the gap is not isolated (the layout is a reconstruction, gu2020.hpp). Band +-1% of the statistic: a regression pin on a deterministic computation (21 trajectory samples move the RVR by < 0.05 points from 41)"
      - name: rvr_csi_paper_method
        kind: rvr
        model: paper_method
        quantity: path_csi
        paper: 9.4
        claim: "Gu 2020 Section 6: type I RVR of CSI is 9.4% over the cylinder range (and CSI rises with it)"
        expect_deviation: [0.99, 1.01]
        why: "KNOWN CONTRADICTION: CSI does not depend on the stroke in the case's reading (RVR 4e-14%, round-off; statistic |RVR - 9.4| / 9.4 = 1.000), so it neither rises nor reaches 9.4%: the constraint stiffnesses (guideway, links) and the constraint wrenches do not change with the cylinder; the stroke changes only the actuator's k_a. With the two driving chains of a chain stacked 60 mm apart, analytic/gu2020 gives 9.25% (readings item 2; not expressible in this planar case). The band fails as soon as CSI varies by 0.1% of the paper's RVR"
      - name: asi_rises_with_the_range
        kind: monotonic
        axis: stroke
        direction: increasing
        model: paper_method
        quantity: path_asi
        claim: "Gu 2020 Section 6: ASI rises (the active stiffness falls) as the cylinder range grows"
        tolerance: 0
        why: "the statistic is the largest fall between neighbouring strokes relative to the largest ASI, exactly 0 for a rising series; ASI rises by about 3% per 0.02 m step (longer oil columns), far above round-off, so no fall is tolerated"
      - name: asi_rises_with_the_range_exact
        kind: monotonic
        axis: stroke
        direction: increasing
        model: analytic
        quantity: path_asi
        claim: "Gu 2020 Section 6: ASI rises (the active stiffness falls) as the cylinder range grows"
        tolerance: 0
        why: "as asi_rises_with_the_range, for the exact screw model of the case (its own limb compliance with the stroke-dependent actuator)"
      - name: tlsi_falls_with_the_range
        kind: monotonic
        axis: stroke
        direction: decreasing
        model: paper_method
        quantity: path_tlsi
        claim: "Gu 2020 Fig 12: TLSI falls for both types as the cylinder range grows"
        tolerance: 0
        why: "the largest rise between neighbouring strokes relative to the largest TLSI, exactly 0 for a falling series; TLSI falls by 1-2% per step"
      - name: tasi_falls_with_the_range
        kind: monotonic
        axis: stroke
        direction: decreasing
        model: paper_method
        quantity: path_tasi
        claim: "Gu 2020 Fig 12: TASI falls for both types as the cylinder range grows"
        tolerance: 0
        why: "the largest rise between neighbouring strokes relative to the largest TASI, exactly 0 for a falling series; TASI falls by about 1% per step"
      - name: ksi_changes_less_than_asi
        kind: rvr
        model: paper_method
        quantity: path_ksi
        quantity2: path_asi
        claim: "Gu 2020 Fig 13: the cylinder range has less effect on KSI (than on the proposed indices)"
        tolerance: 1.0
        why: "'changes little' read as the paper argues it: RVR(KSI) below RVR(ASI) of the same type (the reading of tests/analytic/gu2020_claims_test.cpp), so the statistic RVR(KSI)/RVR(ASI) must stay below 1; measured 0.445 (24.2% against 54.4%). KSI still varies by a quarter over the band: 'little' only relative to ASI"
      - name: asi_type_I_below_type_II
        kind: less_than_other
        other: {case: gu2020_type2_4_2rpr.yaml, sweep: fig11_13_cylinder_range}
        model: paper_method
        quantity: path_asi
        claim: "Gu 2020 Section 6: the ASI of type I is lower (its active stiffness higher) than type II's"
        tolerance: 1.0
        why: "the statistic is the largest ASI ratio type I / type II over the strokes, below 1 when type I is lower at every stroke; measured 0.916 at L = 0.30 m (0.895 at 0.60 m), on the case files' layouts (type II's pivots and barrel fixed at L = 0.38 m)"
      - name: csi_type_I_below_type_II
        kind: less_than_other
        other: {case: gu2020_type2_4_2rpr.yaml, sweep: fig11_13_cylinder_range}
        model: paper_method
        quantity: path_csi
        claim: "Gu 2020 Section 6: the CSI of type I is lower (its constraint stiffness higher) than type II's"
        tolerance: 1.0
        why: "largest CSI ratio type I / type II over the strokes, below 1 when type I is lower at every stroke; measured 0.998 at every stroke (both constant): the claim holds, by 0.2%, because the case keeps type II's layout (analytic/gu2020_study, whose type II pivots move with the stroke, finds type I above type II below L = 0.37 m: gu2020_claims_test)"
      - name: csi_type_I_below_type_II_exact
        kind: less_than_other
        other: {case: gu2020_type2_4_2rpr.yaml, sweep: fig11_13_cylinder_range}
        model: analytic
        quantity: path_csi
        claim: "Gu 2020 Section 6: the CSI of type I is lower (its constraint stiffness higher) than type II's"
        tolerance: 1.0
        why: "as csi_type_I_below_type_II for the exact screw model; measured 0.589"
checks:
  - name: beam_k_y_equals_analytic
    model: beam
    quantity: "K[2,2]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "in-plane y stiffness is carried by the actuation lines (axial compliance, identical in both models; shear does not enter): the models agree to round-off, measured 4.5e-15"
  - name: beam_planar_deflection_equals_analytic
    model: beam
    quantity: "d[1]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "the x deflection under the unit wrench is carried by rows in which the legs work axially, so link shear does not enter and the models agree to round-off of the condensed 6x6 (measured 6.9e-14)"
compare:
  - name: gu2020_type1_vs_type2
    title: "Gu 2020: type I 4-(2PRR) against type II 4-(2RPR)"
    with: gu2020_type2_4_2rpr.yaml
    claim: "Gu 2020 Section 6: type I deforms less than type II in every direction except y, where the two are close (read here as a ratio between 0.8 and 1.25)."
    expect: {x: less, y: close, z: less, rx: less, ry: less, rz: less}
    close_band: [0.8, 1.25]
    # Known contradictions of the claim, as measured (each FAILs if it vanishes):
    known:
      - dof: x
        why: "type I's x deflection under the unit wrench at t1 is 12.3 times type II's by the exact and beam FE models and 6.19 times by the paper's method, on the case files' reconstructed geometry; the sweep check over the map under the platform's weight contradicts the claim too. Cause not established: the geometry read from the garbled OCR, or a load other than the unit wrench behind the paper's statement"
      - dof: z
        models: [paper_method]
        why: "the paper's own method (its printed-method stiffness) gives type I a z deflection 1.04 times type II's, against 0.79 by the exact and beam FE models: its compliance model of the guideways, not the claim, sets the z ratio" 
