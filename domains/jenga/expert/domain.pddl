; Jenga, hand-written expert model (the STAMP baseline of the LAMP paper): towers, stacks,
; pyramids, walls, arches and a ring of arches, built by Tiago from blocks lying in the supply.
; WRITTEN BY domains/jenga/expert_model.py (python -m lamp_pddl.domains.jenga.expert_model); do not edit.
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   base_block_1/2   a block lying on the table in reach in front of the base, across / along its heading
;   base_loc_1/2     the goal marker lying flat in reach of the base, along / across its heading
;   base_loc_k       (k > 2) the marker in reach, lying flat or on end, the heading along one of its axes
;                    (some: outside the ring of arches, facing its centre)
;   base_gripper_1/2 the arm tucked (the start pose) / the hand raised to drive (empty or holding)
;   base_table_1     the base at an end of the table, facing it, the staging spot in reach
;   gripper_block_1/2 the open hand on / the hand holding a block, palm down on its top face, fingers across
;   gripper_block_3/4 the same at the side grasp: 3.5 cm from one end, fingers along the block
;   gripper_block_5/6 the same at the top grasp of a block on end: palm on its upper end face
;   gripper_block_7/8 the same as 1/2, 5 cm from one end (to stand the block at the staging spot)
;   table_block_1/2/3 the block lies flat / stands on end on the table / stands at the staging spot
;   loc_block_k      the block is at slot k of the structures about the marker (expert.yaml)
;   t1_t2_0          in none of the pair's regions
;   free_gripper_block_k  region k of the hand has room for a block (2, 4, 6, 8: the hand is empty)
;   free_loc_block_k      slot k is empty
;   free_table_block_3    the staging spot is empty
; A block comes from the supply (flat on the table at no slot). Laid flat, it is taken by the
; palm grasp (fingers across it; the base faces along the block at the pick, from the end of the
; table at its supply column, and across it at the placement); stood on end, by the side grasp
; (the base faces along it at the pick, and faces the wide face the palm holds at the
; placement), or, for the ring, stood at the staging spot and taken again by the top grasp. It
; is put at a slot while the slots on it (and, laid flat or by the top grasp, the higher ones in
; the hand's way) are empty: a block under another is put first, so each is put on blocks
; already there; the order is the planner's choice. The robot drives with the hand raised; a
; drive takes every other block and marker out of reach (forall/when); where one stays in reach
; after all, the solver sees it in the refined state.
(define (domain jenga_expert)
 (:requirements :strips :typing :conditional-effects)
 (:types base gripper table block loc)
 (:predicates
  (base_block_0 ?b - base ?p - block) (base_block_1 ?b - base ?p - block) (base_block_2 ?b - base ?p - block)
  (base_loc_0 ?b - base ?m - loc) (base_loc_1 ?b - base ?m - loc) (base_loc_2 ?b - base ?m - loc) (base_loc_3 ?b - base ?m - loc) (base_loc_4 ?b - base ?m - loc) (base_loc_5 ?b - base ?m - loc) (base_loc_6 ?b - base ?m - loc) (base_loc_7 ?b - base ?m - loc) (base_loc_8 ?b - base ?m - loc) (base_loc_9 ?b - base ?m - loc) (base_loc_10 ?b - base ?m - loc) (base_loc_11 ?b - base ?m - loc) (base_loc_12 ?b - base ?m - loc) (base_loc_13 ?b - base ?m - loc) (base_loc_14 ?b - base ?m - loc)
  (base_gripper_0 ?b - base ?g - gripper) (base_gripper_1 ?b - base ?g - gripper) (base_gripper_2 ?b - base ?g - gripper)
  (base_table_0 ?b - base ?t - table) (base_table_1 ?b - base ?t - table)
  (gripper_block_0 ?g - gripper ?p - block) (gripper_block_1 ?g - gripper ?p - block) (gripper_block_2 ?g - gripper ?p - block) (gripper_block_3 ?g - gripper ?p - block) (gripper_block_4 ?g - gripper ?p - block) (gripper_block_5 ?g - gripper ?p - block) (gripper_block_6 ?g - gripper ?p - block) (gripper_block_7 ?g - gripper ?p - block) (gripper_block_8 ?g - gripper ?p - block)
  (table_block_0 ?t - table ?p - block) (table_block_1 ?t - table ?p - block) (table_block_2 ?t - table ?p - block) (table_block_3 ?t - table ?p - block)
  (loc_block_0 ?m - loc ?p - block) (loc_block_1 ?m - loc ?p - block) (loc_block_2 ?m - loc ?p - block) (loc_block_3 ?m - loc ?p - block) (loc_block_4 ?m - loc ?p - block) (loc_block_5 ?m - loc ?p - block) (loc_block_6 ?m - loc ?p - block) (loc_block_7 ?m - loc ?p - block) (loc_block_8 ?m - loc ?p - block) (loc_block_9 ?m - loc ?p - block) (loc_block_10 ?m - loc ?p - block) (loc_block_11 ?m - loc ?p - block) (loc_block_12 ?m - loc ?p - block) (loc_block_13 ?m - loc ?p - block) (loc_block_14 ?m - loc ?p - block) (loc_block_15 ?m - loc ?p - block) (loc_block_16 ?m - loc ?p - block) (loc_block_17 ?m - loc ?p - block) (loc_block_18 ?m - loc ?p - block) (loc_block_19 ?m - loc ?p - block) (loc_block_20 ?m - loc ?p - block) (loc_block_21 ?m - loc ?p - block) (loc_block_22 ?m - loc ?p - block) (loc_block_23 ?m - loc ?p - block) (loc_block_24 ?m - loc ?p - block) (loc_block_25 ?m - loc ?p - block) (loc_block_26 ?m - loc ?p - block) (loc_block_27 ?m - loc ?p - block) (loc_block_28 ?m - loc ?p - block) (loc_block_29 ?m - loc ?p - block) (loc_block_30 ?m - loc ?p - block) (loc_block_31 ?m - loc ?p - block) (loc_block_32 ?m - loc ?p - block) (loc_block_33 ?m - loc ?p - block) (loc_block_34 ?m - loc ?p - block) (loc_block_35 ?m - loc ?p - block) (loc_block_36 ?m - loc ?p - block) (loc_block_37 ?m - loc ?p - block) (loc_block_38 ?m - loc ?p - block) (loc_block_39 ?m - loc ?p - block) (loc_block_40 ?m - loc ?p - block) (loc_block_41 ?m - loc ?p - block) (loc_block_42 ?m - loc ?p - block) (loc_block_43 ?m - loc ?p - block) (loc_block_44 ?m - loc ?p - block) (loc_block_45 ?m - loc ?p - block) (loc_block_46 ?m - loc ?p - block) (loc_block_47 ?m - loc ?p - block) (loc_block_48 ?m - loc ?p - block) (loc_block_49 ?m - loc ?p - block) (loc_block_50 ?m - loc ?p - block) (loc_block_51 ?m - loc ?p - block) (loc_block_52 ?m - loc ?p - block) (loc_block_53 ?m - loc ?p - block) (loc_block_54 ?m - loc ?p - block) (loc_block_55 ?m - loc ?p - block) (loc_block_56 ?m - loc ?p - block) (loc_block_57 ?m - loc ?p - block) (loc_block_58 ?m - loc ?p - block) (loc_block_59 ?m - loc ?p - block) (loc_block_60 ?m - loc ?p - block) (loc_block_61 ?m - loc ?p - block) (loc_block_62 ?m - loc ?p - block) (loc_block_63 ?m - loc ?p - block) (loc_block_64 ?m - loc ?p - block) (loc_block_65 ?m - loc ?p - block) (loc_block_66 ?m - loc ?p - block) (loc_block_67 ?m - loc ?p - block) (loc_block_68 ?m - loc ?p - block) (loc_block_69 ?m - loc ?p - block) (loc_block_70 ?m - loc ?p - block) (loc_block_71 ?m - loc ?p - block) (loc_block_72 ?m - loc ?p - block) (loc_block_73 ?m - loc ?p - block)
  (free_gripper_block_1 ?g - gripper) (free_gripper_block_2 ?g - gripper) (free_gripper_block_3 ?g - gripper) (free_gripper_block_4 ?g - gripper) (free_gripper_block_5 ?g - gripper) (free_gripper_block_6 ?g - gripper) (free_gripper_block_7 ?g - gripper) (free_gripper_block_8 ?g - gripper)
  (free_table_block_1 ?t - table) (free_table_block_2 ?t - table) (free_table_block_3 ?t - table)
  (free_loc_block_1 ?m - loc) (free_loc_block_2 ?m - loc) (free_loc_block_3 ?m - loc) (free_loc_block_4 ?m - loc) (free_loc_block_5 ?m - loc) (free_loc_block_6 ?m - loc) (free_loc_block_7 ?m - loc) (free_loc_block_8 ?m - loc) (free_loc_block_9 ?m - loc) (free_loc_block_10 ?m - loc) (free_loc_block_11 ?m - loc) (free_loc_block_12 ?m - loc) (free_loc_block_13 ?m - loc) (free_loc_block_14 ?m - loc) (free_loc_block_15 ?m - loc) (free_loc_block_16 ?m - loc) (free_loc_block_17 ?m - loc) (free_loc_block_18 ?m - loc) (free_loc_block_19 ?m - loc) (free_loc_block_20 ?m - loc) (free_loc_block_21 ?m - loc) (free_loc_block_22 ?m - loc) (free_loc_block_23 ?m - loc) (free_loc_block_24 ?m - loc) (free_loc_block_25 ?m - loc) (free_loc_block_26 ?m - loc) (free_loc_block_27 ?m - loc) (free_loc_block_28 ?m - loc) (free_loc_block_29 ?m - loc) (free_loc_block_30 ?m - loc) (free_loc_block_31 ?m - loc) (free_loc_block_32 ?m - loc) (free_loc_block_33 ?m - loc) (free_loc_block_34 ?m - loc) (free_loc_block_35 ?m - loc) (free_loc_block_36 ?m - loc) (free_loc_block_37 ?m - loc) (free_loc_block_38 ?m - loc) (free_loc_block_39 ?m - loc) (free_loc_block_40 ?m - loc) (free_loc_block_41 ?m - loc) (free_loc_block_42 ?m - loc) (free_loc_block_43 ?m - loc) (free_loc_block_44 ?m - loc) (free_loc_block_45 ?m - loc) (free_loc_block_46 ?m - loc) (free_loc_block_47 ?m - loc) (free_loc_block_48 ?m - loc) (free_loc_block_49 ?m - loc) (free_loc_block_50 ?m - loc) (free_loc_block_51 ?m - loc) (free_loc_block_52 ?m - loc) (free_loc_block_53 ?m - loc) (free_loc_block_54 ?m - loc) (free_loc_block_55 ?m - loc) (free_loc_block_56 ?m - loc) (free_loc_block_57 ?m - loc) (free_loc_block_58 ?m - loc) (free_loc_block_59 ?m - loc) (free_loc_block_60 ?m - loc) (free_loc_block_61 ?m - loc) (free_loc_block_62 ?m - loc) (free_loc_block_63 ?m - loc) (free_loc_block_64 ?m - loc) (free_loc_block_65 ?m - loc) (free_loc_block_66 ?m - loc) (free_loc_block_67 ?m - loc) (free_loc_block_68 ?m - loc) (free_loc_block_69 ?m - loc) (free_loc_block_70 ?m - loc) (free_loc_block_71 ?m - loc) (free_loc_block_72 ?m - loc) (free_loc_block_73 ?m - loc))

 ; raise the tucked arm (the start pose) to the driving pose
 (:action raise_arm
  :parameters (?b - base ?g - gripper)
  :precondition (and (base_gripper_1 ?b ?g) (free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_1 ?b ?g))))

 ; drive, empty-handed with the hand raised, until a block lying on the table is in reach across
 ; the base's heading (for the palm grasp) ...
 (:action drive_to_block
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_gripper_2 ?b ?g) (free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g) (table_block_1 ?t ?p))
  :effect (and (base_block_1 ?b ?p) (base_table_0 ?b ?t) (not (base_block_0 ?b ?p)) (not (base_block_2 ?b ?p))
               (not (base_table_1 ?b ?t))
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o)) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o)) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o)) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o)) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o)) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o)) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o)) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o)) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o)) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o)) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o)) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o)) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o)) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o)) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o) (not (= ?o ?t))) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))))

 ; ... or along it (for the side grasp, or the palm grasp from a table end)
 (:action drive_along_block
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_gripper_2 ?b ?g) (free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g) (table_block_1 ?t ?p))
  :effect (and (base_block_2 ?b ?p) (base_table_0 ?b ?t) (not (base_block_0 ?b ?p)) (not (base_block_1 ?b ?p))
               (not (base_table_1 ?b ?t))
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o)) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o)) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o)) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o)) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o)) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o)) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o)) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o)) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o)) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o)) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o)) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o)) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o)) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o)) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o) (not (= ?o ?t))) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))))

 ; the open hand goes down onto the top face of a block in the supply (on the table, at no slot), the block along the base's heading
 (:action approach_along
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (base_block_2 ?b ?p) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g) (free_gripper_block_2 ?g) (free_gripper_block_3 ?g) (free_gripper_block_4 ?g) (free_gripper_block_5 ?g) (free_gripper_block_6 ?g) (free_gripper_block_7 ?g) (free_gripper_block_8 ?g)
                     (table_block_1 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (gripper_block_1 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_1 ?g)) (not (base_gripper_2 ?b ?g))))

 ; take hold
 (:action grasp
  :parameters (?g - gripper ?p - block)
  :precondition (and (gripper_block_1 ?g ?p) (free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g))
  :effect (and (gripper_block_2 ?g ?p) (free_gripper_block_1 ?g) (not (gripper_block_1 ?g ?p)) (not (free_gripper_block_2 ?g))))

 ; pull the held block a few cm up off the table (straight up, out from between its neighbours)
 (:action pull_up_along
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p) (base_block_2 ?b ?p))
  :effect (and (table_block_0 ?t ?p) (base_block_0 ?b ?p) (not (table_block_1 ?t ?p)) (not (base_block_2 ?b ?p))))

 ; raise the held block to the driving pose
 (:action lift
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))

 ; ... or onto its top face near one end, fingers along it (the side grasp), the block along the base's heading
 (:action approach_side
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (base_block_2 ?b ?p) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g) (free_gripper_block_2 ?g) (free_gripper_block_3 ?g) (free_gripper_block_4 ?g) (free_gripper_block_5 ?g) (free_gripper_block_6 ?g) (free_gripper_block_7 ?g) (free_gripper_block_8 ?g)
                     (table_block_1 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (gripper_block_3 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_3 ?g)) (not (base_gripper_2 ?b ?g))))

 ; ... or onto its top face near one end, fingers along it (the side grasp), the block across the base's heading
 (:action approach_side_across
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (base_block_1 ?b ?p) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g) (free_gripper_block_2 ?g) (free_gripper_block_3 ?g) (free_gripper_block_4 ?g) (free_gripper_block_5 ?g) (free_gripper_block_6 ?g) (free_gripper_block_7 ?g) (free_gripper_block_8 ?g)
                     (table_block_1 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (gripper_block_3 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_3 ?g)) (not (base_gripper_2 ?b ?g))))

 ; take hold
 (:action grasp_side
  :parameters (?g - gripper ?p - block)
  :precondition (and (gripper_block_3 ?g ?p) (free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g))
  :effect (and (gripper_block_4 ?g ?p) (free_gripper_block_3 ?g) (not (gripper_block_3 ?g ?p)) (not (free_gripper_block_4 ?g))))

 ; pull the held block a few cm up off the table (straight up, out from between its neighbours)
 (:action pull_up_side
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p) (base_block_2 ?b ?p))
  :effect (and (table_block_0 ?t ?p) (base_block_0 ?b ?p) (not (table_block_1 ?t ?p)) (not (base_block_2 ?b ?p))))

 ; pull the held block a few cm up off the table (straight up, out from between its neighbours)
 (:action pull_up_side_across
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p) (base_block_1 ?b ?p))
  :effect (and (table_block_0 ?t ?p) (base_block_0 ?b ?p) (not (table_block_1 ?t ?p)) (not (base_block_1 ?b ?p))))

 ; raise the held block to the driving pose
 (:action lift_side
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))

 ; ... or onto its top face 5 cm from one end, fingers across it (to stand it at the staging spot), the block along the base's heading
 (:action approach_stage
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (base_block_2 ?b ?p) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g) (free_gripper_block_2 ?g) (free_gripper_block_3 ?g) (free_gripper_block_4 ?g) (free_gripper_block_5 ?g) (free_gripper_block_6 ?g) (free_gripper_block_7 ?g) (free_gripper_block_8 ?g)
                     (table_block_1 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (gripper_block_7 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_7 ?g)) (not (base_gripper_2 ?b ?g))))

 ; take hold
 (:action grasp_stage
  :parameters (?g - gripper ?p - block)
  :precondition (and (gripper_block_7 ?g ?p) (free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g))
  :effect (and (gripper_block_8 ?g ?p) (free_gripper_block_7 ?g) (not (gripper_block_7 ?g ?p)) (not (free_gripper_block_8 ?g))))

 ; pull the held block a few cm up off the table (straight up, out from between its neighbours)
 (:action pull_up_stage
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_8 ?g ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p) (base_block_2 ?b ?p))
  :effect (and (table_block_0 ?t ?p) (base_block_0 ?b ?p) (not (table_block_1 ?t ?p)) (not (base_block_2 ?b ?p))))

 ; raise the held block to the driving pose
 (:action lift_stage
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_8 ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))

 ; drive, holding a block by the palm grasp near one end with the hand raised, to an end of the table, the
 ; staging spot ahead (a block whose place has no room for the side grasp is stood there first,
 ; and taken again by the top grasp)
 (:action drive_to_staging
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_8 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_table_1 ?b ?t) (not (base_table_0 ?b ?t))
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o)) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o)) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o)) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o)) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o)) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o)) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o)) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o)) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o)) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o)) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o)) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o)) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o)) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o)) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o) (not (= ?o ?t))) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))))

 ; stand the held block on end at the staging spot, while it is empty: turned a quarter about its
 ; width, the held end up, the palm then against a wide face, the fingers across it (level); any
 ; block of the supply can be taken so, where the side grasp finds no room between neighbours
 (:action stand_at_staging
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_8 ?g ?p) (base_gripper_2 ?b ?g) (base_table_1 ?b ?t) (table_block_0 ?t ?p)
                     (loc_block_0 ?m ?p) (free_table_block_3 ?t))
  :effect (and (table_block_3 ?t ?p) (base_gripper_0 ?b ?g)
               (not (table_block_0 ?t ?p)) (not (free_table_block_3 ?t)) (not (base_gripper_2 ?b ?g))))

 ; the open hand goes down onto the upper end of the block standing at the staging spot (the top grasp)
 (:action approach_top
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_table_1 ?b ?t) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (table_block_3 ?t ?p)
                     (free_gripper_block_1 ?g) (free_gripper_block_2 ?g) (free_gripper_block_3 ?g) (free_gripper_block_4 ?g) (free_gripper_block_5 ?g) (free_gripper_block_6 ?g) (free_gripper_block_7 ?g) (free_gripper_block_8 ?g))
  :effect (and (gripper_block_5 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_5 ?g)) (not (base_gripper_2 ?b ?g))))

 ; take hold
 (:action grasp_top
  :parameters (?g - gripper ?p - block)
  :precondition (and (gripper_block_5 ?g ?p) (free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g))
  :effect (and (gripper_block_6 ?g ?p) (free_gripper_block_5 ?g) (not (gripper_block_5 ?g ?p)) (not (free_gripper_block_6 ?g))))

 ; lift the held block a few cm off the staging spot
 (:action pull_up_top
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_0 ?b ?g) (table_block_3 ?t ?p))
  :effect (and (table_block_0 ?t ?p) (free_table_block_3 ?t) (not (table_block_3 ?t ?p))))

 ; raise the held block to the driving pose
 (:action lift_top
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))

 ; drive, holding a block (palm grasp) with the hand raised, until the marker lies flat in reach along the base's heading (to lay the block across the marker)
 (:action drive_along_marker
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_1 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, ... or across it (to lay the block along the marker)
 (:action drive_across_marker
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_2 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (side grasp) with the hand raised, until base_loc_2 holds (the marker lying flat, the heading along its -y axis)
 (:action drive_to_marker_2_side
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_2 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_4 holds (the marker on end, the heading along its -y axis)
 (:action drive_to_marker_4
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_4 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_5 holds (the marker on end, the heading along its -y axis)
 (:action drive_to_marker_5
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_5 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (top grasp) with the hand raised, until base_loc_5 holds (the marker on end, the heading along its -y axis)
 (:action drive_to_marker_5_top
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_5 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_6 holds (the marker on end, the heading along (0.000, -0.500, -0.866) in its frame)
 (:action drive_to_marker_6
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_6 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (top grasp) with the hand raised, until base_loc_6 holds (the marker on end, the heading along (0.000, -0.500, -0.866) in its frame)
 (:action drive_to_marker_6_top
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_6 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_7 holds (the marker on end, the heading along (0.000, -0.500, 0.866) in its frame)
 (:action drive_to_marker_7
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_7 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (top grasp) with the hand raised, until base_loc_7 holds (the marker on end, the heading along (0.000, -0.500, 0.866) in its frame)
 (:action drive_to_marker_7_top
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_7 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (side grasp) with the hand raised, until base_loc_8 holds (the marker on end, the heading along its -z axis)
 (:action drive_to_marker_8_side
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_8 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (side grasp) with the hand raised, until base_loc_9 holds (the marker on end, the heading along its +z axis)
 (:action drive_to_marker_9_side
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_9 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_10 holds (the marker on end, the heading along (0.000, 0.500, -0.866) in its frame)
 (:action drive_to_marker_10
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_10 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (top grasp) with the hand raised, until base_loc_10 holds (the marker on end, the heading along (0.000, 0.500, -0.866) in its frame)
 (:action drive_to_marker_10_top
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_10 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_11 holds (the marker on end, the heading along (0.000, 0.500, 0.866) in its frame)
 (:action drive_to_marker_11
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_11 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (top grasp) with the hand raised, until base_loc_11 holds (the marker on end, the heading along (0.000, 0.500, 0.866) in its frame)
 (:action drive_to_marker_11_top
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_11 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (side grasp) with the hand raised, until base_loc_12 holds (the marker lying flat, the heading along its +y axis)
 (:action drive_to_marker_12_side
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_12 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_13 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_13 holds (the marker on end, the heading along its +y axis)
 (:action drive_to_marker_13
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_13 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_14 ?b ?m))))

 ; drive, holding a block (palm grasp) with the hand raised, until base_loc_14 holds (the marker on end, the heading along its +y axis)
 (:action drive_to_marker_14
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_14 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m))))

 ; drive, holding a block (top grasp) with the hand raised, until base_loc_14 holds (the marker on end, the heading along its +y axis)
 (:action drive_to_marker_14_top
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_14 ?b ?m)
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - block) (when (and (base_block_2 ?b ?o) (not (= ?o ?p))) (and (not (base_block_2 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_3 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_3 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_4 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_4 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_5 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_5 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_6 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_6 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_7 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_7 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_8 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_8 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_9 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_9 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_10 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_10 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_11 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_11 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_12 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_12 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_13 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_13 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_14 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_14 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - table) (when (and (base_table_1 ?b ?o)) (and (not (base_table_1 ?b ?o)) (base_table_0 ?b ?o))))
               (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m)) (not (base_loc_2 ?b ?m)) (not (base_loc_3 ?b ?m)) (not (base_loc_4 ?b ?m)) (not (base_loc_5 ?b ?m)) (not (base_loc_6 ?b ?m)) (not (base_loc_7 ?b ?m)) (not (base_loc_8 ?b ?m)) (not (base_loc_9 ?b ?m)) (not (base_loc_10 ?b ?m)) (not (base_loc_11 ?b ?m)) (not (base_loc_12 ?b ?m)) (not (base_loc_13 ?b ?m))))

 ; lay the held block at slot 1 (on the table), while slots 8, 9, 10, 11, 14, 15, 16, 17, 18, 19, 20, 22, 23, 25, 26, 27, 28, 29, 30, 31, 33, 34, 35, 36, 37, 38, 40, 41, 42, 64 on it or in the hand's way are empty
 (:action place_at_slot_1
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_1 ?m) (free_loc_block_8 ?m) (free_loc_block_9 ?m) (free_loc_block_10 ?m) (free_loc_block_11 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m) (free_loc_block_64 ?m))
  :effect (and (loc_block_1 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_1 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 2 (on the table), while slots 8, 10, 11, 12, 13, 14, 17, 18, 19, 20, 21, 22, 23, 25, 29, 30, 31, 36, 37, 38, 42 on it or in the hand's way are empty
 (:action place_at_slot_2
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_2 ?m) (free_loc_block_8 ?m) (free_loc_block_10 ?m) (free_loc_block_11 ?m) (free_loc_block_12 ?m) (free_loc_block_13 ?m) (free_loc_block_14 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_21 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_25 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_2 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_2 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 3 (on the table), while slots 11, 12, 13, 20, 21 on it or in the hand's way are empty
 (:action place_at_slot_3
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_3 ?m) (free_loc_block_11 ?m) (free_loc_block_12 ?m) (free_loc_block_13 ?m) (free_loc_block_20 ?m) (free_loc_block_21 ?m))
  :effect (and (loc_block_3 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_3 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 4 (on the table), while slots 8, 9, 10, 11, 14, 15, 16, 17, 18, 19, 20, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_4
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_4 ?m) (free_loc_block_8 ?m) (free_loc_block_9 ?m) (free_loc_block_10 ?m) (free_loc_block_11 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_4 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_4 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 5 (on the table), while slots 8, 9, 10, 11, 14, 15, 16, 17, 18, 19, 20, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_5
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_5 ?m) (free_loc_block_8 ?m) (free_loc_block_9 ?m) (free_loc_block_10 ?m) (free_loc_block_11 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_5 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_5 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 6 (on the table), while slots 9, 14, 15, 16, 17, 18, 22, 23, 24, 26, 27, 28, 29, 31, 32, 33, 34, 35, 36, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_6
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_6 ?m) (free_loc_block_9 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_6 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_6 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 7 (on the table), while slots 9, 14, 15, 16, 17, 18, 22, 23, 24, 26, 27, 28, 29, 31, 32, 33, 34, 35, 36, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_7
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_7 ?m) (free_loc_block_9 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_7 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_7 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 8 (at level 1), while slots 19, 20, 22, 23, 25, 26, 27, 28, 29, 30, 31, 33, 34, 35, 36, 37, 38, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_8 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_8 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_8 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 9 (at level 1), while slots 19, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_9 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_9 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_9 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 10 (at level 1), while slots 19, 20, 22, 23, 25, 26, 27, 28, 29, 30, 31, 33, 34, 35, 36, 37, 38, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_10
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_10 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_10 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_10 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 11 (at level 1), while slots 19, 20, 21, 22, 23, 25, 29, 30, 31, 36, 37, 38, 42 on it or in the hand's way are empty
 (:action place_at_slot_11
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_11 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_21 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_25 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_11 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_11 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 12 (at level 1), while slots 20, 21 on it or in the hand's way are empty
 (:action place_at_slot_12
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_12 ?m) (free_loc_block_20 ?m) (free_loc_block_21 ?m))
  :effect (and (loc_block_12 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_12 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 13 (at level 1), while slots 20, 21 on it or in the hand's way are empty
 (:action place_at_slot_13
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_13 ?m) (free_loc_block_20 ?m) (free_loc_block_21 ?m))
  :effect (and (loc_block_13 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_13 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 14 (at level 1), while slots 19, 20, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_14
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_14 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_14 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_14 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 15 (at level 1), while slots 19, 22, 23, 24, 25, 26, 27, 28, 30, 31, 32, 33, 34, 35, 37, 38, 39, 40, 41 on it or in the hand's way are empty
 (:action place_at_slot_15
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_15 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m))
  :effect (and (loc_block_15 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_15 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 16 (at level 1), while slots 19, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 47, 51 on it or in the hand's way are empty
 (:action place_at_slot_16
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_16 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m) (free_loc_block_47 ?m) (free_loc_block_51 ?m))
  :effect (and (loc_block_16 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_16 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 17 (at level 1), while slots 19, 20, 22, 23, 24, 25, 26, 28, 29, 30, 31, 32, 33, 35, 36, 37, 38, 39, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_17
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_17 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_17 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_17 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 18 (at level 1), while slots 19, 20, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_18
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_18 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_18 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_18 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 19 (at level 2), while slots 25, 26, 27, 28, 29, 30, 31, 33, 34, 35, 36, 37, 38, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_19
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_19 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_19 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_19 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 20 (at level 2), while slots 25, 29, 30, 31, 36, 37, 38, 42 on it or in the hand's way are empty
 (:action place_at_slot_20
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_20 ?m) (free_loc_block_25 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_20 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_20 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 21 (at level 2)
 (:action place_at_slot_21
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_21 ?m))
  :effect (and (loc_block_21 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_21 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 22 (at level 2), while slots 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_22
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_22 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_22 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_22 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 23 (at level 2), while slots 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_23
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_23 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_23 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_23 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 24 (at level 2), while slots 26, 27, 28, 29, 31, 32, 33, 34, 35, 36, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_24
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_24 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_24 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_24 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 25 (at level 3), while slots 30, 31, 33, 34, 35, 36, 37, 38, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_25
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_25 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_25 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_25 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 26 (at level 3), while slots 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_26
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_26 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_26 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_26 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 27 (at level 3), while slots 30, 31, 32, 33, 34, 35, 37, 38, 39, 40, 41 on it or in the hand's way are empty
 (:action place_at_slot_27
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_27 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m))
  :effect (and (loc_block_27 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_27 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 28 (at level 3), while slots 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_28
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_28 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_28 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_28 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 29 (at level 3), while slots 30, 31, 32, 33, 35, 36, 37, 38, 39, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_29
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_29 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_29 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 30 (at level 4), while slots 33, 34, 35, 36, 37, 38, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_30
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_30 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_30 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_30 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 31 (at level 4), while slots 33, 34, 35, 36, 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_31
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_31 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_31 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_31 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 32 (at level 4), while slots 33, 34, 35, 36, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_32
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_32 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_32 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_32 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 33 (at level 5), while slots 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_33
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_33 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_33 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_33 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 34 (at level 5), while slots 37, 38, 39, 40, 41 on it or in the hand's way are empty
 (:action place_at_slot_34
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_34 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m))
  :effect (and (loc_block_34 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_34 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 35 (at level 5), while slots 37, 38, 39, 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_35
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_35 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_35 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_35 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 36 (at level 5), while slots 37, 38, 39, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_36
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_36 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_36 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 37 (at level 6), while slots 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_37
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_37 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_37 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_37 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 38 (at level 6), while slots 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_38
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_38 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_38 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 39 (at level 6), while slots 40, 41, 42 on it or in the hand's way are empty
 (:action place_at_slot_39
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_39 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_39 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 40 (at level 7)
 (:action place_at_slot_40
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_40 ?m))
  :effect (and (loc_block_40 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_40 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 41 (at level 7)
 (:action place_at_slot_41
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_41 ?m))
  :effect (and (loc_block_41 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_41 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 42 (at level 7)
 (:action place_at_slot_42
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_42 ?m))
  :effect (and (loc_block_42 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_42 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 1 (on the table), while slots 8, 9, 10, 14, 15, 16, 17, 64 on it are empty from base_loc_8
 (:action stand_at_slot_1_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_1 ?m) (free_loc_block_8 ?m) (free_loc_block_9 ?m) (free_loc_block_10 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_64 ?m))
  :effect (and (loc_block_1 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_1 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 1 (on the table), while slots 8, 9, 10, 14, 15, 16, 17, 64 on it are empty from base_loc_9
 (:action stand_at_slot_1_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_1 ?m) (free_loc_block_8 ?m) (free_loc_block_9 ?m) (free_loc_block_10 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_64 ?m))
  :effect (and (loc_block_1 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_1 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 1 (on the table), while slots 8, 9, 10, 14, 15, 16, 17, 64, 66 on it or in the hand's way are empty from base_loc_14
 (:action stand_top_at_slot_1_14
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_14 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_1 ?m) (free_loc_block_8 ?m) (free_loc_block_9 ?m) (free_loc_block_10 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_64 ?m) (free_loc_block_66 ?m))
  :effect (and (loc_block_1 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_1 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 43 (on the table), while slots 62 on it are empty from base_loc_8
 (:action stand_at_slot_43_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_43 ?m) (free_loc_block_62 ?m))
  :effect (and (loc_block_43 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_43 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 43 (on the table), while slots 62 on it are empty from base_loc_9
 (:action stand_at_slot_43_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_43 ?m) (free_loc_block_62 ?m))
  :effect (and (loc_block_43 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_43 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 44 (on the table), while slots 62 on it are empty from base_loc_8
 (:action stand_at_slot_44_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_44 ?m) (free_loc_block_62 ?m))
  :effect (and (loc_block_44 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_44 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 44 (on the table), while slots 62 on it are empty from base_loc_9
 (:action stand_at_slot_44_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_44 ?m) (free_loc_block_62 ?m))
  :effect (and (loc_block_44 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_44 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 45 (on the table), while slots 63 on it are empty from base_loc_8
 (:action stand_at_slot_45_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_45 ?m) (free_loc_block_63 ?m))
  :effect (and (loc_block_45 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_45 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 45 (on the table), while slots 63 on it are empty from base_loc_9
 (:action stand_at_slot_45_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_45 ?m) (free_loc_block_63 ?m))
  :effect (and (loc_block_45 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_45 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 46 (on the table), while slots 63 on it are empty from base_loc_8
 (:action stand_at_slot_46_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_46 ?m) (free_loc_block_63 ?m))
  :effect (and (loc_block_46 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_46 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 46 (on the table), while slots 63 on it are empty from base_loc_9
 (:action stand_at_slot_46_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_46 ?m) (free_loc_block_63 ?m))
  :effect (and (loc_block_46 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_46 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 47 (at level 2), while slots 41 on it are empty from base_loc_2
 (:action stand_at_slot_47_2
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_47 ?m) (free_loc_block_41 ?m))
  :effect (and (loc_block_47 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_47 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 47 (at level 2), while slots 41 on it are empty from base_loc_12
 (:action stand_at_slot_47_12
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_12 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_47 ?m) (free_loc_block_41 ?m))
  :effect (and (loc_block_47 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_47 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 48 (on the table), while slots 64 on it are empty from base_loc_8
 (:action stand_at_slot_48_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_48 ?m) (free_loc_block_64 ?m))
  :effect (and (loc_block_48 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_48 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 48 (on the table), while slots 64 on it are empty from base_loc_9
 (:action stand_at_slot_48_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_48 ?m) (free_loc_block_64 ?m))
  :effect (and (loc_block_48 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_48 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 48 (on the table), while slots 64, 65 on it or in the hand's way are empty from base_loc_14
 (:action stand_top_at_slot_48_14
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_14 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_48 ?m) (free_loc_block_64 ?m) (free_loc_block_65 ?m))
  :effect (and (loc_block_48 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_48 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 49 (on the table), while slots 64, 65 on it or in the hand's way are empty from base_loc_11
 (:action stand_top_at_slot_49_11
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_11 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_49 ?m) (free_loc_block_64 ?m) (free_loc_block_65 ?m))
  :effect (and (loc_block_49 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_49 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 50 (on the table), while slots 64, 66 on it or in the hand's way are empty from base_loc_10
 (:action stand_top_at_slot_50_10
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_10 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_50 ?m) (free_loc_block_64 ?m) (free_loc_block_66 ?m))
  :effect (and (loc_block_50 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_50 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 51 (at level 2), while slots 41 on it are empty from base_loc_2
 (:action stand_at_slot_51_2
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_51 ?m) (free_loc_block_41 ?m))
  :effect (and (loc_block_51 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_51 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 51 (at level 2), while slots 41 on it are empty from base_loc_12
 (:action stand_at_slot_51_12
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_12 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_51 ?m) (free_loc_block_41 ?m))
  :effect (and (loc_block_51 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_51 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block (top grasp) on end at slot 52 (on the table), while slots 65, 68 on it or in the hand's way are empty from base_loc_11
 (:action stand_top_at_slot_52_11
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_11 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_52 ?m) (free_loc_block_65 ?m) (free_loc_block_68 ?m))
  :effect (and (loc_block_52 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_52 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 53 (on the table), while slots 66, 69 on it or in the hand's way are empty from base_loc_10
 (:action stand_top_at_slot_53_10
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_10 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_53 ?m) (free_loc_block_66 ?m) (free_loc_block_69 ?m))
  :effect (and (loc_block_53 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_53 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 54 (on the table), while slots 67 on it are empty from base_loc_8
 (:action stand_at_slot_54_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_54 ?m) (free_loc_block_67 ?m))
  :effect (and (loc_block_54 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_54 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 54 (on the table), while slots 67 on it are empty from base_loc_9
 (:action stand_at_slot_54_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_54 ?m) (free_loc_block_67 ?m))
  :effect (and (loc_block_54 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_54 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 55 (on the table), while slots 67 on it are empty from base_loc_8
 (:action stand_at_slot_55_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_55 ?m) (free_loc_block_67 ?m))
  :effect (and (loc_block_55 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_55 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block on end at slot 55 (on the table), while slots 67 on it are empty from base_loc_9
 (:action stand_at_slot_55_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_55 ?m) (free_loc_block_67 ?m))
  :effect (and (loc_block_55 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_55 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 56 (on the table), while slots 65, 68 on it or in the hand's way are empty from base_loc_7
 (:action stand_top_at_slot_56_7
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_7 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_56 ?m) (free_loc_block_65 ?m) (free_loc_block_68 ?m))
  :effect (and (loc_block_56 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_56 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 57 (on the table), while slots 66, 69 on it or in the hand's way are empty from base_loc_6
 (:action stand_top_at_slot_57_6
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_6 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_57 ?m) (free_loc_block_66 ?m) (free_loc_block_69 ?m))
  :effect (and (loc_block_57 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_57 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 58 (on the table), while slots 68, 70 on it or in the hand's way are empty from base_loc_7
 (:action stand_top_at_slot_58_7
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_7 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_58 ?m) (free_loc_block_68 ?m) (free_loc_block_70 ?m))
  :effect (and (loc_block_58 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_58 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 59 (on the table), while slots 69, 70 on it or in the hand's way are empty from base_loc_6
 (:action stand_top_at_slot_59_6
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_6 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_59 ?m) (free_loc_block_69 ?m) (free_loc_block_70 ?m))
  :effect (and (loc_block_59 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_59 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 60 (on the table), while slots 68, 70 on it or in the hand's way are empty from base_loc_5
 (:action stand_top_at_slot_60_5
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_5 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_60 ?m) (free_loc_block_68 ?m) (free_loc_block_70 ?m))
  :effect (and (loc_block_60 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_60 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; stand the held block (top grasp) on end at slot 61 (on the table), while slots 69, 70 on it or in the hand's way are empty from base_loc_5
 (:action stand_top_at_slot_61_5
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_5 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_61 ?m) (free_loc_block_69 ?m) (free_loc_block_70 ?m))
  :effect (and (loc_block_61 ?m ?p) (base_gripper_0 ?b ?g) (table_block_2 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_61 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 62 (at level 1) from base_loc_4
 (:action place_at_slot_62_4
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_4 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_62 ?m))
  :effect (and (loc_block_62 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_62 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 62 (at level 1) from base_loc_13
 (:action place_at_slot_62_13
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_13 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_62 ?m))
  :effect (and (loc_block_62 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_62 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 63 (at level 1) from base_loc_4
 (:action place_at_slot_63_4
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_4 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_63 ?m))
  :effect (and (loc_block_63 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_63 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 63 (at level 1) from base_loc_13
 (:action place_at_slot_63_13
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_13 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_63 ?m))
  :effect (and (loc_block_63 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_63 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 64 (at level 1), while slots 71, 72 on it or in the hand's way are empty from base_loc_4
 (:action place_at_slot_64_4
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_4 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_64 ?m) (free_loc_block_71 ?m) (free_loc_block_72 ?m))
  :effect (and (loc_block_64 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_64 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 64 (at level 1), while slots 71, 72 on it or in the hand's way are empty from base_loc_13
 (:action place_at_slot_64_13
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_13 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_64 ?m) (free_loc_block_71 ?m) (free_loc_block_72 ?m))
  :effect (and (loc_block_64 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_64 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 64 (at level 1), while slots 71, 72 on it or in the hand's way are empty from base_loc_14
 (:action place_at_slot_64_14
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_14 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_64 ?m) (free_loc_block_71 ?m) (free_loc_block_72 ?m))
  :effect (and (loc_block_64 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_64 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 65 (at level 1) from base_loc_11
 (:action place_at_slot_65_11
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_11 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_65 ?m))
  :effect (and (loc_block_65 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_65 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 66 (at level 1) from base_loc_10
 (:action place_at_slot_66_10
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_10 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_66 ?m))
  :effect (and (loc_block_66 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_66 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 67 (at level 1) from base_loc_4
 (:action place_at_slot_67_4
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_4 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_67 ?m))
  :effect (and (loc_block_67 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_67 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 67 (at level 1) from base_loc_13
 (:action place_at_slot_67_13
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_13 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_67 ?m))
  :effect (and (loc_block_67 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_67 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 68 (at level 1) from base_loc_7
 (:action place_at_slot_68_7
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_7 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_68 ?m))
  :effect (and (loc_block_68 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_68 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 69 (at level 1) from base_loc_6
 (:action place_at_slot_69_6
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_6 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_69 ?m))
  :effect (and (loc_block_69 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_69 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 70 (at level 1) from base_loc_5
 (:action place_at_slot_70_5
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_5 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_70 ?m))
  :effect (and (loc_block_70 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_70 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 71 (at level 2), while slots 73 on it are empty from base_loc_8
 (:action stand_at_slot_71_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_71 ?m) (free_loc_block_73 ?m))
  :effect (and (loc_block_71 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_71 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 71 (at level 2), while slots 73 on it are empty from base_loc_9
 (:action stand_at_slot_71_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_71 ?m) (free_loc_block_73 ?m))
  :effect (and (loc_block_71 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_71 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 72 (at level 2), while slots 73 on it are empty from base_loc_8
 (:action stand_at_slot_72_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_8 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_72 ?m) (free_loc_block_73 ?m))
  :effect (and (loc_block_72 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_72 ?m)) (not (base_gripper_2 ?b ?g))))

 ; stand the held block on end at slot 72 (at level 2), while slots 73 on it are empty from base_loc_9
 (:action stand_at_slot_72_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_9 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_72 ?m) (free_loc_block_73 ?m))
  :effect (and (loc_block_72 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_72 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 73 (at level 3) from base_loc_4
 (:action place_at_slot_73_4
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_4 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_73 ?m))
  :effect (and (loc_block_73 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_73 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 73 (at level 3) from base_loc_13
 (:action place_at_slot_73_13
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_13 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_73 ?m))
  :effect (and (loc_block_73 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_73 ?m)) (not (base_gripper_2 ?b ?g))))

 ; let go of a placed block
 (:action release
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_1 ?g ?p) (free_gripper_block_2 ?g) (not (gripper_block_2 ?g ?p)) (not (free_gripper_block_1 ?g))))

 ; raise the open hand from the block it let go of to the driving pose
 (:action retreat
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_1 ?g ?p) (free_gripper_block_2 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g) (base_gripper_2 ?b ?g)
               (not (gripper_block_1 ?g ?p)) (not (base_gripper_0 ?b ?g))))

 ; let go of a block stood on end (the side grasp)
 (:action release_side
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_4 ?g ?p) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_3 ?g ?p) (free_gripper_block_4 ?g) (not (gripper_block_4 ?g ?p)) (not (free_gripper_block_3 ?g))))

 ; raise the open hand from the block it let go of to the driving pose
 (:action retreat_side
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_3 ?g ?p) (free_gripper_block_4 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_0 ?g ?p) (free_gripper_block_3 ?g) (base_gripper_2 ?b ?g)
               (not (gripper_block_3 ?g ?p)) (not (base_gripper_0 ?b ?g))))

 ; let go of a block stood on end (the top grasp)
 (:action release_top
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_5 ?g ?p) (free_gripper_block_6 ?g) (not (gripper_block_6 ?g ?p)) (not (free_gripper_block_5 ?g))))

 ; raise the open hand from the block it let go of to the driving pose
 (:action retreat_top
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_5 ?g ?p) (free_gripper_block_6 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_0 ?g ?p) (free_gripper_block_5 ?g) (base_gripper_2 ?b ?g)
               (not (gripper_block_5 ?g ?p)) (not (base_gripper_0 ?b ?g))))

 ; let go of a block stood at the staging spot
 (:action release_stage
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_8 ?g ?p) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_7 ?g ?p) (free_gripper_block_8 ?g) (not (gripper_block_8 ?g ?p)) (not (free_gripper_block_7 ?g))))

 ; raise the open hand from the block it let go of to the driving pose
 (:action retreat_stage
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_7 ?g ?p) (free_gripper_block_8 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_0 ?g ?p) (free_gripper_block_7 ?g) (base_gripper_2 ?b ?g)
               (not (gripper_block_7 ?g ?p)) (not (base_gripper_0 ?b ?g))))
)
