# Zhang & Fang 2018, "Stiffness Characteristics Analysis of a Novel 3-DOF Parallel Kinematic
# Machine Tool": the redundantly actuated, overconstrained 2RPU-2SPR at its home pose.
name: zhang2018_2rpu2spr_home
title: Zhang 2018 2RPU-2SPR at the home pose (Table I)
citation: "H. Zhang, H. Fang, Stiffness characteristics analysis of a novel 3-DOF parallel kinematic machine tool (2018); papers/zhang2018_2RPU-2SPR.txt"
description: |
  Four legs of one solid round rod (d = 30 mm, A = 7.06e-4 m2) each. Chains 1 and 3 (theta = 0,
  180 deg, plane xz) are S-P-R: spherical joint on the base, the actuated prismatic joint, a
  revolute joint on the platform whose axis is the platform v axis. Chains 2 and 4 (theta = 90,
  270 deg, plane yz) are R-P-U: a revolute joint on the base parallel to X, the actuated prismatic
  joint, a universal joint whose first axis is parallel to the base R (link side) and whose
  second axis is the platform v axis. Home pose alpha = beta = 0, z = 853 mm.
  Expected result: K33 = 4 EA/l (z/l)^2 = 5.81e8 N/m, K11 = K22 ~ 3.3e7 N/m; 1/C11 is two orders
  smaller because x translation couples with rotation about y.
notes:
  - "Base and platform squares from eq 8 with r_b = 565 mm, r_a = 278 mm, theta_i = (i-1) 90 deg."
  - "The actuators are taken rigid: the paper's model counts only the elastic links (Section IV)."
  - "The link is one rod between the joint centres (eq 18 uses l_i, the full leg length)."
  - "The paper's Table II k_w is K(6,6) (eq 26) printed in 1e4 N*m/rad; eq 27 prints K66 = 0.0008e8 = 8e4, consistent."
  - "Iz = 3.97e-8 m4 is pi d^4/64 for d = 30 mm; the circle section reproduces A and Iz of Table I."
units: {length: mm, force: N, angle: deg, modulus: Pa}
materials:
  steel: {E: 2.06e11, G: 7.69e10}
sections:
  rod30: {shape: circle, d: 30}
base:
  points:
    B1: [565, 0, 0]
    B2: [0, 565, 0]
    B3: [-565, 0, 0]
    B4: [0, -565, 0]
platform:
  reference_point: [0, 0, 0]
  points:
    A1: [278, 0, 0]
    A2: [0, 278, 0]
    A3: [-278, 0, 0]
    A4: [0, -278, 0]
limbs:
  - name: chain1
    base: B1
    platform: A1
    segments: [{section: rod30, material: steel, length: rest}]
    joints:
      - {type: S, at: base}
      - {type: P, at: base, axis: leg, actuated: true}
      - {type: R, at: platform, axis: [0, 1, 0]}
  - name: chain2
    base: B2
    platform: A2
    segments: [{section: rod30, material: steel, length: rest}]
    joints:
      - {type: R, at: base, axis: [1, 0, 0]}
      - {type: P, at: base, axis: leg, actuated: true}
      - {type: U, at: platform, axis: [0, 1, 0]}
  - name: chain3
    base: B3
    platform: A3
    segments: [{section: rod30, material: steel, length: rest}]
    joints:
      - {type: S, at: base}
      - {type: P, at: base, axis: leg, actuated: true}
      - {type: R, at: platform, axis: [0, 1, 0]}
  - name: chain4
    base: B4
    platform: A4
    segments: [{section: rod30, material: steel, length: rest}]
    joints:
      - {type: R, at: base, axis: [1, 0, 0]}
      - {type: P, at: base, axis: leg, actuated: true}
      - {type: U, at: platform, axis: [0, 1, 0]}
poses:
  - {name: home, alpha: 0, beta: 0, z: 853}
mesh:
  beam_elements_per_segment: 8
analytic: {model: generic, paper_method: zhang2018}
paper:
  - {name: k_x, quantity: "K[1,1]", unit: N/um, analytic: 32.97, fea: 31.68, where: "Table II"}
  - {name: k_y, quantity: "K[2,2]", unit: N/um, analytic: 32.97, fea: 30.89, where: "Table II"}
  - {name: k_z, quantity: "K[3,3]", unit: N/um, analytic: 581.36, fea: 578.41, where: "Table II"}
  - {name: k_w, quantity: "K[6,6]", unit: 1e4 N*m/rad, analytic: 8, fea: 7.86, where: "Table II (k_w = K(6,6), eq 26)"}
  - {name: K15, quantity: "K[1,5]", unit: 1e8, analytic: 0.2719, where: "eq 27"}
  - {name: K24, quantity: "K[2,4]", unit: 1e8, analytic: -0.2713, where: "eq 27"}
  - {name: K44, quantity: "K[4,4]", unit: 1e8, analytic: 0.2252, where: "eq 27"}
  - {name: K55, quantity: "K[5,5]", unit: 1e8, analytic: 0.2248, where: "eq 27"}
variants:
  - name: rpu_u_locked_about_v
    description: "The literal constraint rows of eq 23 put two couple rows in each RPU chain (along the leg and along e1 x leg), which together span every couple normal to x: as if each RPU's universal joint were locked about its platform axis v, leaving an R about x (an R-P-R chain). A reading, not a proven one."
    joints:
      chain2.U: {type: R, axis: [1, 0, 0]}
      chain4.U: {type: R, axis: [1, 0, 0]}
    checks:
      - name: locked_u_analytic_k_w_vs_paper_analytic
        model: analytic
        quantity: "K[6,6]"
        reference: {paper: k_w.analytic}
        expect_deviation: [0.040, 0.047]
        why: "READING, measured +4.36%: with the U locked about v the exact model gives K66 = 8.35e4 against the paper's 8e4 (the base case: -42.2%), and K11 rises by 0.63%. The band pins the measured value: the check fails if the reading stops reproducing the printed value this closely"
      - name: locked_u_beam_k_w_vs_paper_fea
        model: beam
        quantity: "K[6,6]"
        reference: {paper: k_w.fea}
        expect_deviation: [0.057, 0.064]
        why: "READING, measured +6.05%: the beam model of the same variant against the paper's FEA 7.86e4 (the base case: -41.2%)"
  - name: spr_s_as_u
    description: "Each SPR's spherical joint read as a universal joint whose axes are both normal to the leg at home (v, and v x leg), so the SPR leg cannot spin about its own axis: the idle spin the S admits is locked. A reading of what the paper's joint blocks might do."
    joints:
      chain1.S: {type: U, axis: [0.947778, 0, 0.318889]}
      chain3.S: {type: U, axis: [0.947778, 0, -0.318889]}
checks:
  # --- stiffx's exact screw model against the paper's analytic values (Table II, eq 27) ---
  - name: analytic_k_x_vs_paper_analytic
    model: analytic
    quantity: "K[1,1]"
    reference: {paper: k_x.analytic}
    tolerance: 5.0e-4
    why: "K11 follows from Table I data alone; Table II prints 4 digits (half a digit is 1.5e-4) from Table I inputs that are themselves rounded (A = 7.06e-4 printed); measured +2.5e-4, 5e-4 bounds both roundings"
  - name: analytic_k_y_vs_paper_analytic
    model: analytic
    quantity: "K[2,2]"
    reference: {paper: k_y.analytic}
    tolerance: 5.0e-4
    why: "as k_x; measured +1.2e-4"
  - name: analytic_k_z_vs_paper_analytic
    model: analytic
    quantity: "K[3,3]"
    reference: {paper: k_z.analytic}
    tolerance: 5.0e-4
    why: "k_z = 4 EA/l (853/900)^2 from Table I data; 5 printed digits (half a digit 9e-6) plus the rounding of A; measured +1e-5"
  - name: analytic_K15_vs_eq27
    model: analytic
    quantity: "K[1,5]"
    reference: {paper: K15.analytic}
    tolerance: 1.0e-3
    why: "eq 27 prints 4 digits (half a digit 1.8e-4) from rounded Table I inputs; measured -3e-5"
  - name: analytic_K24_vs_eq27
    model: analytic
    quantity: "K[2,4]"
    reference: {paper: K24.analytic}
    tolerance: 1.0e-3
    why: "as K15; measured -6e-5"
  - name: analytic_K44_vs_eq27
    model: analytic
    quantity: "K[4,4]"
    reference: {paper: K44.analytic}
    tolerance: 1.0e-3
    why: "as K15; measured -2.6e-4"
  - name: analytic_K55_vs_eq27
    model: analytic
    quantity: "K[5,5]"
    reference: {paper: K55.analytic}
    tolerance: 1.0e-3
    why: "as K15; measured -6.6e-4, the largest of the eq 27 entries (still within 4 digits of rounded inputs)"
  - name: analytic_k_w_vs_paper_analytic
    model: analytic
    quantity: "K[6,6]"
    reference: {paper: k_w.analytic}
    expect_deviation: [-0.425, -0.419]
    why: "KNOWN DEVIATION, measured -42.19%: the exact model gives K66 = 4.62e4 against the paper's 8e4. The paper's own closed form (analytic/zhang2018, eqs 18-25) gives 4.06e4 however read; the literal eq 23 rows (RPU's U locked about v) give 8.35e4 (variant rpu_u_locked_about_v, +4.4%), a reading, not a proof. Unexplained; the band (+-0.3 points) pins the measured value, which depends only on Table I data"
  # --- the paper's own method (eqs 18-25) as stiffx implements it, against its printed values ---
  - name: paper_method_k_x_vs_paper_analytic
    model: paper_method
    quantity: "K[1,1]"
    reference: {paper: k_x.analytic}
    tolerance: 5.0e-4
    why: "the paper's closed form with Table I's inputs taken from the case (A = pi 15^2 mm^2, not the printed 7.06e-4); 4 printed digits plus input rounding, as for the exact model"
  - name: paper_method_k_z_vs_paper_analytic
    model: paper_method
    quantity: "K[3,3]"
    reference: {paper: k_z.analytic}
    tolerance: 5.0e-4
    why: "as k_x: k_z = 4 EA/l (z/l)^2 in the paper's method too"
  - name: paper_method_k_w_vs_paper_analytic
    model: paper_method
    quantity: "K[6,6]"
    reference: {paper: k_w.analytic}
    expect_deviation: [-0.494, -0.488]
    why: "KNOWN DEVIATION, measured -49.1%: the paper's own eqs 18-25 (RPU couple with torsion and bending in series) give K66 = 4.07e4, not the printed 8e4; the exact model gives 4.62e4 and the locked-U variant 8.35e4. The paper's equations do not reproduce its own Table II k_w. Band +-0.3 points"
  # --- the models against each other: exact where the physics is the same ---
  - name: beam_K33_equals_analytic
    model: beam
    quantity: "K[3,3]"
    reference: {model: analytic}
    tolerance: 1.0e-8
    why: "K33 is the axial stiffness of the four legs; shear does not enter it, so beam FE and screw model are the same mechanics and agree to solver round-off (measured 4.9e-13)"
  - name: solid_k_z_vs_beam
    model: solid
    quantity: "K[3,3]"
    reference: {model: beam}
    tolerance: 0.005
    why: "the same four rods meshed as curved tet10 solids; the Timoshenko beam is exact for a prismatic rod under end loads, so the gap is the rigid (RBE2) end faces, which suppress the Poisson contraction at the rod ends (+0.3% by the report's RBE2-vs-RBE3 row), plus discretisation; measured +0.18% (quick) and +0.25% (default), 0.5% bounds both"
  # --- stiffx's FE models against the paper's FEA column (Table II) ---
  - name: beam_k_x_vs_paper_fea
    model: beam
    quantity: "K[1,1]"
    reference: {paper: k_x.fea}
    expect_deviation: [0.039, 0.043]
    why: "KNOWN DEVIATION, measured +4.10%: the paper's own analytic value is 4.1% above its FEA, and stiffx's beam equals the paper's analytic k_x to 2.5e-4, so it sits above the paper's FEA by the paper's own gap (its ANSYS joint modelling is not given). Beam values do not change with the mesh level (1e-9); the band (+-0.2 points) catches any model change"
  - name: beam_k_y_vs_paper_fea
    model: beam
    quantity: "K[2,2]"
    reference: {paper: k_y.fea}
    expect_deviation: [0.065, 0.070]
    why: "KNOWN DEVIATION, measured +6.75%: as k_x, the paper's own analytic-vs-FEA gap in y is 6.7% (32.97 against 30.89); band +-0.25 points"
  - name: beam_k_z_vs_paper_fea
    model: beam
    quantity: "K[3,3]"
    reference: {paper: k_z.fea}
    expect_deviation: [0.0045, 0.0057]
    why: "KNOWN DEVIATION, measured +0.511%: the paper's own analytic-vs-FEA gap in z (581.36 against 578.41); band +-0.06 points"
  - name: beam_k_w_vs_paper_fea
    model: beam
    quantity: "K[6,6]"
    reference: {paper: k_w.fea}
    expect_deviation: [-0.415, -0.409]
    why: "KNOWN DEVIATION, measured -41.19%: the beam model gives 4.62e4 like the exact screw model, the paper's FEA 7.86e4; see analytic_k_w_vs_paper_analytic for the readings tried (variant rpu_u_locked_about_v comes within +6.1% of the paper's FEA). Band +-0.3 points"
  - name: solid_k_x_vs_paper_fea
    model: solid
    quantity: "K[1,1]"
    reference: {paper: k_x.fea}
    expect_deviation: [0.041, 0.046]
    why: "KNOWN DEVIATION, measured +4.29% (quick) and +4.36% (default): the paper's own +4.1% gap plus the RBE2 end-face stiffening and discretisation of the solid model (+0.2-0.3%); the band covers both mesh levels"
  - name: solid_k_y_vs_paper_fea
    model: solid
    quantity: "K[2,2]"
    reference: {paper: k_y.fea}
    expect_deviation: [0.067, 0.072]
    why: "KNOWN DEVIATION, measured +6.95% (quick) and +7.02% (default): the paper's +6.7% gap plus the solid's +0.2-0.3%"
  - name: solid_k_z_vs_paper_fea
    model: solid
    quantity: "K[3,3]"
    reference: {paper: k_z.fea}
    expect_deviation: [0.006, 0.0085]
    why: "KNOWN DEVIATION, measured +0.70% (quick) and +0.77% (default): the paper's +0.51% gap plus the solid's +0.2-0.3%"
  - name: solid_k_w_vs_paper_fea
    model: solid
    quantity: "K[6,6]"
    reference: {paper: k_w.fea}
    expect_deviation: [-0.415, -0.404]
    why: "KNOWN DEVIATION, measured -40.76% (quick) and -41.06% (default): as beam_k_w_vs_paper_fea; the solid model changes K66 by under 1% with the mesh"
sweep:
  - name: fig4_alpha_beta
    title: "Zhang 2018 Fig 4: k_x, k_y, k_z, k_w over alpha, beta in [-40, 40] deg at z = 853 mm"
    grid:
      alpha: [-40, 40, 9]
      beta: [-40, 40, 9]
    fixed: {z: 853}
