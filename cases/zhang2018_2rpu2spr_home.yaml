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
analytic: {model: generic}
paper:
  - {name: k_x, quantity: "K[1,1]", unit: N/um, analytic: 32.97, fea: 31.68, where: "Table II"}
  - {name: k_y, quantity: "K[2,2]", unit: N/um, analytic: 32.97, fea: 30.89, where: "Table II"}
  - {name: k_z, quantity: "K[3,3]", unit: N/um, analytic: 581.36, fea: 578.41, where: "Table II"}
  - {name: k_w, quantity: "K[6,6]", unit: 1e4 N*m/rad, analytic: 8, fea: 7.86, where: "Table II (k_w = K(6,6), eq 26)"}
  - {name: K15, quantity: "K[1,5]", unit: 1e8, analytic: 0.2719, where: "eq 27"}
  - {name: K24, quantity: "K[2,4]", unit: 1e8, analytic: -0.2713, where: "eq 27"}
  - {name: K44, quantity: "K[4,4]", unit: 1e8, analytic: 0.2252, where: "eq 27"}
  - {name: K55, quantity: "K[5,5]", unit: 1e8, analytic: 0.2248, where: "eq 27"}
checks:
  - name: beam_K33_equals_analytic
    model: beam
    quantity: "K[3,3]"
    reference: {model: analytic}
    tolerance: 1.0e-3
    why: "K33 is the axial stiffness of the four legs; shear does not enter, so beam and screw model agree to round-off; 1e-3 leaves room only for the generic model's omitted Timoshenko shear in the coupled terms"
  - name: analytic_k_z_vs_paper_analytic
    model: analytic
    quantity: "K[3,3]"
    reference: {paper: k_z.analytic}
    tolerance: 0.005
    why: "k_z = 4 EA/l (853/900)^2 depends only on Table I data; 0.5% covers the rounding of A = 7.06e-4 printed to 3 digits"
  - name: beam_k_z_vs_paper_fea
    model: beam
    quantity: "K[3,3]"
    reference: {paper: k_z.fea}
    tolerance: 0.02
    why: "ANSYS solid legs with joint blocks are softer than a beam; the paper's own analytic-vs-FEA gap is 0.5%, 2% allows for its unknown joint modelling"
  - name: beam_k_x_vs_paper_fea
    model: beam
    quantity: "K[1,1]"
    reference: {paper: k_x.fea}
    tolerance: 0.06
    why: "K11 is dominated by the SPR legs' axial stiffness (x component 287/900); the paper's analytic-vs-FEA gap is 4%, 6% allows it plus shear"
  - name: analytic_K15_vs_paper
    model: analytic
    quantity: "K[1,5]"
    reference: {paper: K15.analytic}
    tolerance: 0.01
    why: "K15 = -z * K11 coupling from the SPR actuation lines; 1% covers rounding of the printed 4 digits and of A"
  - name: solid_k_z_vs_beam
    model: solid
    quantity: "K[3,3]"
    reference: {model: beam}
    tolerance: 0.01
    why: "the same four rods meshed as curved tet10 solids; the Timoshenko beam is exact for a prismatic rod under end loads, so the gap is the rigid (RBE2) end faces, which suppress the Poisson contraction at the rod ends (+0.3% by the report's RBE2-vs-RBE3 row), plus discretisation (GCI about 0.02% at the default level; the quick level is within 0.1% of it); 1% bounds both"
  - name: solid_k_z_vs_paper_fea
    model: solid
    quantity: "K[3,3]"
    reference: {paper: k_z.fea}
    tolerance: 0.02
    why: "as beam_k_z_vs_paper_fea: ANSYS solid legs with joint blocks, unknown joint modelling; the paper's own analytic-vs-FEA gap is 0.5%, 2% allows for it plus the 0.3% end-face stiffening"
  - name: solid_k_x_vs_paper_fea
    model: solid
    quantity: "K[1,1]"
    reference: {paper: k_x.fea}
    tolerance: 0.06
    why: "as beam_k_x_vs_paper_fea: the paper's analytic-vs-FEA gap is 4%, 6% allows it plus shear and the 0.3% end-face stiffening"
