; Jenga, hand-written expert model (the STAMP baseline of the LAMP paper): towers, stacks,
; pyramids and walls of flat blocks, built by Tiago from blocks lying in the supply.
; WRITTEN BY domains/jenga/expert_model.py (python -m lamp_pddl.domains.jenga.expert_model); do not edit.
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   base_block_1     a block lying on the table in reach in front of the base, across its heading
;   base_loc_1/2     the goal marker in reach of the base, along / across its heading
;   base_gripper_1/2 the arm tucked (the start pose) / the hand raised to drive (empty or holding)
;   gripper_block_1/2 the open hand on / the hand holding a block, palm down on its top face, fingers across
;   table_block_1    the block lies flat on the table
;   loc_block_k      the block lies at slot k of the structures about the marker (expert.yaml)
;   t1_t2_0          in none of the pair's regions
;   free_gripper_block_k  region k of the hand has room for a block (2: the hand is empty)
;   free_loc_block_k      slot k is empty
; A block comes from the supply (flat on the table at no slot) in one grasp (fingers across it, so
; the base faces across the block at the pick and across the block's slot at the placement) and is
; laid at a slot while the slots on it are empty: a block under another is laid first, so each is
; laid on blocks already there; the order is the planner's choice. The robot drives with the hand
; raised; a drive takes every other block and marker out of reach (forall/when); where one stays
; in reach after all, the solver sees it in the refined state.
(define (domain jenga_expert)
 (:requirements :strips :typing :conditional-effects)
 (:types base gripper table block loc)
 (:predicates
  (base_block_0 ?b - base ?p - block) (base_block_1 ?b - base ?p - block)
  (base_loc_0 ?b - base ?m - loc) (base_loc_1 ?b - base ?m - loc) (base_loc_2 ?b - base ?m - loc)
  (base_gripper_0 ?b - base ?g - gripper) (base_gripper_1 ?b - base ?g - gripper) (base_gripper_2 ?b - base ?g - gripper)
  (gripper_block_0 ?g - gripper ?p - block) (gripper_block_1 ?g - gripper ?p - block) (gripper_block_2 ?g - gripper ?p - block)
  (table_block_0 ?t - table ?p - block) (table_block_1 ?t - table ?p - block)
  (loc_block_0 ?m - loc ?p - block) (loc_block_1 ?m - loc ?p - block) (loc_block_2 ?m - loc ?p - block) (loc_block_3 ?m - loc ?p - block) (loc_block_4 ?m - loc ?p - block) (loc_block_5 ?m - loc ?p - block) (loc_block_6 ?m - loc ?p - block) (loc_block_7 ?m - loc ?p - block) (loc_block_8 ?m - loc ?p - block) (loc_block_9 ?m - loc ?p - block) (loc_block_10 ?m - loc ?p - block) (loc_block_11 ?m - loc ?p - block) (loc_block_12 ?m - loc ?p - block) (loc_block_13 ?m - loc ?p - block) (loc_block_14 ?m - loc ?p - block) (loc_block_15 ?m - loc ?p - block) (loc_block_16 ?m - loc ?p - block) (loc_block_17 ?m - loc ?p - block) (loc_block_18 ?m - loc ?p - block) (loc_block_19 ?m - loc ?p - block) (loc_block_20 ?m - loc ?p - block) (loc_block_21 ?m - loc ?p - block) (loc_block_22 ?m - loc ?p - block) (loc_block_23 ?m - loc ?p - block) (loc_block_24 ?m - loc ?p - block) (loc_block_25 ?m - loc ?p - block) (loc_block_26 ?m - loc ?p - block) (loc_block_27 ?m - loc ?p - block) (loc_block_28 ?m - loc ?p - block) (loc_block_29 ?m - loc ?p - block) (loc_block_30 ?m - loc ?p - block) (loc_block_31 ?m - loc ?p - block) (loc_block_32 ?m - loc ?p - block) (loc_block_33 ?m - loc ?p - block) (loc_block_34 ?m - loc ?p - block) (loc_block_35 ?m - loc ?p - block) (loc_block_36 ?m - loc ?p - block) (loc_block_37 ?m - loc ?p - block) (loc_block_38 ?m - loc ?p - block) (loc_block_39 ?m - loc ?p - block) (loc_block_40 ?m - loc ?p - block) (loc_block_41 ?m - loc ?p - block) (loc_block_42 ?m - loc ?p - block)
  (free_gripper_block_1 ?g - gripper) (free_gripper_block_2 ?g - gripper)
  (free_loc_block_1 ?m - loc) (free_loc_block_2 ?m - loc) (free_loc_block_3 ?m - loc) (free_loc_block_4 ?m - loc) (free_loc_block_5 ?m - loc) (free_loc_block_6 ?m - loc) (free_loc_block_7 ?m - loc) (free_loc_block_8 ?m - loc) (free_loc_block_9 ?m - loc) (free_loc_block_10 ?m - loc) (free_loc_block_11 ?m - loc) (free_loc_block_12 ?m - loc) (free_loc_block_13 ?m - loc) (free_loc_block_14 ?m - loc) (free_loc_block_15 ?m - loc) (free_loc_block_16 ?m - loc) (free_loc_block_17 ?m - loc) (free_loc_block_18 ?m - loc) (free_loc_block_19 ?m - loc) (free_loc_block_20 ?m - loc) (free_loc_block_21 ?m - loc) (free_loc_block_22 ?m - loc) (free_loc_block_23 ?m - loc) (free_loc_block_24 ?m - loc) (free_loc_block_25 ?m - loc) (free_loc_block_26 ?m - loc) (free_loc_block_27 ?m - loc) (free_loc_block_28 ?m - loc) (free_loc_block_29 ?m - loc) (free_loc_block_30 ?m - loc) (free_loc_block_31 ?m - loc) (free_loc_block_32 ?m - loc) (free_loc_block_33 ?m - loc) (free_loc_block_34 ?m - loc) (free_loc_block_35 ?m - loc) (free_loc_block_36 ?m - loc) (free_loc_block_37 ?m - loc) (free_loc_block_38 ?m - loc) (free_loc_block_39 ?m - loc) (free_loc_block_40 ?m - loc) (free_loc_block_41 ?m - loc) (free_loc_block_42 ?m - loc))

 ; raise the tucked arm (the start pose) to the driving pose
 (:action raise_arm
  :parameters (?b - base ?g - gripper)
  :precondition (and (base_gripper_1 ?b ?g) (free_gripper_block_2 ?g))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_1 ?b ?g))))

 ; drive, empty-handed with the hand raised, until a block lying on the table is in reach
 (:action drive_to_block
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_gripper_2 ?b ?g) (free_gripper_block_2 ?g) (table_block_1 ?t ?p))
  :effect (and (base_block_1 ?b ?p) (not (base_block_0 ?b ?p))
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o)) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o)) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))))

 ; the open hand goes down onto the top face of a block in the supply (on the table, at no slot)
 (:action approach
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (base_block_1 ?b ?p) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g)
                     (free_gripper_block_2 ?g) (table_block_1 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (gripper_block_1 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_1 ?g)) (not (base_gripper_2 ?b ?g))))

 ; take hold
 (:action grasp
  :parameters (?g - gripper ?p - block)
  :precondition (and (gripper_block_1 ?g ?p) (free_gripper_block_2 ?g))
  :effect (and (gripper_block_2 ?g ?p) (free_gripper_block_1 ?g) (not (gripper_block_1 ?g ?p)) (not (free_gripper_block_2 ?g))))

 ; pull the held block a few cm up off the table (straight up, out from between its neighbours)
 (:action pull_up
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p) (base_block_1 ?b ?p))
  :effect (and (table_block_0 ?t ?p) (base_block_0 ?b ?p) (not (table_block_1 ?t ?p)) (not (base_block_1 ?b ?p))))

 ; raise the held block to the driving pose
 (:action lift
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))

 ; drive, holding a block with the hand raised, until the marker is in reach along the base's heading
 ; (to lay the block across the marker)
 (:action drive_along_marker
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_1 ?b ?m) (not (base_loc_0 ?b ?m)) (not (base_loc_2 ?b ?m))
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))))

 ; ... or across it (to lay the block along the marker)
 (:action drive_across_marker
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_2 ?b ?m) (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m))
   (forall (?o - block) (when (and (base_block_1 ?b ?o) (not (= ?o ?p))) (and (not (base_block_1 ?b ?o)) (base_block_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_1 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_1 ?b ?o)) (base_loc_0 ?b ?o))))
   (forall (?o - loc) (when (and (base_loc_2 ?b ?o) (not (= ?o ?m))) (and (not (base_loc_2 ?b ?o)) (base_loc_0 ?b ?o))))))

 ; lay the held block at slot 1 (on the table), while slots 8, 9, 10, 14, 15, 16, 17 on it are empty
 (:action place_at_slot_1
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_1 ?m) (free_loc_block_8 ?m) (free_loc_block_9 ?m) (free_loc_block_10 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m))
  :effect (and (loc_block_1 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_1 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 2 (on the table), while slots 10, 11, 12 on it are empty
 (:action place_at_slot_2
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_2 ?m) (free_loc_block_10 ?m) (free_loc_block_11 ?m) (free_loc_block_12 ?m))
  :effect (and (loc_block_2 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_2 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 3 (on the table), while slots 12, 13 on it are empty
 (:action place_at_slot_3
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_3 ?m) (free_loc_block_12 ?m) (free_loc_block_13 ?m))
  :effect (and (loc_block_3 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_3 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 4 (on the table), while slots 9, 14, 15, 16, 17, 18 on it are empty
 (:action place_at_slot_4
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_4 ?m) (free_loc_block_9 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m))
  :effect (and (loc_block_4 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_4 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 5 (on the table), while slots 9, 14, 15, 16, 17, 18 on it are empty
 (:action place_at_slot_5
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_5 ?m) (free_loc_block_9 ?m) (free_loc_block_14 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m))
  :effect (and (loc_block_5 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_5 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 6 (on the table), while slots 15, 16, 17, 18 on it are empty
 (:action place_at_slot_6
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_6 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m))
  :effect (and (loc_block_6 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_6 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 7 (on the table), while slots 15, 16, 17, 18 on it are empty
 (:action place_at_slot_7
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_7 ?m) (free_loc_block_15 ?m) (free_loc_block_16 ?m) (free_loc_block_17 ?m) (free_loc_block_18 ?m))
  :effect (and (loc_block_7 ?m ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_7 ?m)) (not (base_gripper_2 ?b ?g)) (not (table_block_0 ?t ?p))))

 ; lay the held block at slot 8 (in layer 1), while slots 19 on it are empty
 (:action place_at_slot_8
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_8 ?m) (free_loc_block_19 ?m))
  :effect (and (loc_block_8 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_8 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 9 (in layer 1), while slots 19, 22, 23 on it are empty
 (:action place_at_slot_9
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_9 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m))
  :effect (and (loc_block_9 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_9 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 10 (in layer 1), while slots 19, 20 on it are empty
 (:action place_at_slot_10
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_10 ?m) (free_loc_block_19 ?m) (free_loc_block_20 ?m))
  :effect (and (loc_block_10 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_10 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 11 (in layer 1), while slots 20 on it are empty
 (:action place_at_slot_11
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_11 ?m) (free_loc_block_20 ?m))
  :effect (and (loc_block_11 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_11 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 12 (in layer 1), while slots 20, 21 on it are empty
 (:action place_at_slot_12
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_12 ?m) (free_loc_block_20 ?m) (free_loc_block_21 ?m))
  :effect (and (loc_block_12 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_12 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 13 (in layer 1), while slots 21 on it are empty
 (:action place_at_slot_13
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_13 ?m) (free_loc_block_21 ?m))
  :effect (and (loc_block_13 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_13 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 14 (in layer 1), while slots 19, 22, 23 on it are empty
 (:action place_at_slot_14
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_14 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m))
  :effect (and (loc_block_14 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_14 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 15 (in layer 1), while slots 19, 22, 23, 24 on it are empty
 (:action place_at_slot_15
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_15 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m))
  :effect (and (loc_block_15 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_15 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 16 (in layer 1), while slots 19, 22, 23, 24 on it are empty
 (:action place_at_slot_16
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_16 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m))
  :effect (and (loc_block_16 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_16 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 17 (in layer 1), while slots 19, 22, 23, 24 on it are empty
 (:action place_at_slot_17
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_17 ?m) (free_loc_block_19 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m))
  :effect (and (loc_block_17 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_17 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 18 (in layer 1), while slots 22, 23, 24 on it are empty
 (:action place_at_slot_18
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_18 ?m) (free_loc_block_22 ?m) (free_loc_block_23 ?m) (free_loc_block_24 ?m))
  :effect (and (loc_block_18 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_18 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 19 (in layer 2), while slots 25, 26, 27, 28, 29 on it are empty
 (:action place_at_slot_19
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_19 ?m) (free_loc_block_25 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m))
  :effect (and (loc_block_19 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_19 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 20 (in layer 2)
 (:action place_at_slot_20
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_20 ?m))
  :effect (and (loc_block_20 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_20 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 21 (in layer 2)
 (:action place_at_slot_21
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_21 ?m))
  :effect (and (loc_block_21 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_21 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 22 (in layer 2), while slots 26, 27, 28, 29 on it are empty
 (:action place_at_slot_22
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_22 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m))
  :effect (and (loc_block_22 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_22 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 23 (in layer 2), while slots 26, 27, 28, 29 on it are empty
 (:action place_at_slot_23
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_23 ?m) (free_loc_block_26 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m))
  :effect (and (loc_block_23 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_23 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 24 (in layer 2), while slots 27, 28, 29 on it are empty
 (:action place_at_slot_24
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_24 ?m) (free_loc_block_27 ?m) (free_loc_block_28 ?m) (free_loc_block_29 ?m))
  :effect (and (loc_block_24 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_24 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 25 (in layer 3), while slots 30 on it are empty
 (:action place_at_slot_25
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_25 ?m) (free_loc_block_30 ?m))
  :effect (and (loc_block_25 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_25 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 26 (in layer 3), while slots 30, 31 on it are empty
 (:action place_at_slot_26
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_26 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m))
  :effect (and (loc_block_26 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_26 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 27 (in layer 3), while slots 30, 31, 32 on it are empty
 (:action place_at_slot_27
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_27 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m))
  :effect (and (loc_block_27 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_27 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 28 (in layer 3), while slots 30, 31, 32 on it are empty
 (:action place_at_slot_28
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_28 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m))
  :effect (and (loc_block_28 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_28 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 29 (in layer 3), while slots 30, 31, 32 on it are empty
 (:action place_at_slot_29
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_29 ?m) (free_loc_block_30 ?m) (free_loc_block_31 ?m) (free_loc_block_32 ?m))
  :effect (and (loc_block_29 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_29 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 30 (in layer 4), while slots 33, 34, 35, 36 on it are empty
 (:action place_at_slot_30
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_30 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m))
  :effect (and (loc_block_30 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_30 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 31 (in layer 4), while slots 33, 34, 35, 36 on it are empty
 (:action place_at_slot_31
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_31 ?m) (free_loc_block_33 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m))
  :effect (and (loc_block_31 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_31 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 32 (in layer 4), while slots 34, 35, 36 on it are empty
 (:action place_at_slot_32
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_32 ?m) (free_loc_block_34 ?m) (free_loc_block_35 ?m) (free_loc_block_36 ?m))
  :effect (and (loc_block_32 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_32 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 33 (in layer 5), while slots 37, 38 on it are empty
 (:action place_at_slot_33
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_33 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m))
  :effect (and (loc_block_33 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_33 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 34 (in layer 5), while slots 37, 38, 39 on it are empty
 (:action place_at_slot_34
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_34 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m))
  :effect (and (loc_block_34 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_34 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 35 (in layer 5), while slots 37, 38, 39 on it are empty
 (:action place_at_slot_35
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_35 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m))
  :effect (and (loc_block_35 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_35 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 36 (in layer 5), while slots 37, 38, 39 on it are empty
 (:action place_at_slot_36
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_36 ?m) (free_loc_block_37 ?m) (free_loc_block_38 ?m) (free_loc_block_39 ?m))
  :effect (and (loc_block_36 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_36 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 37 (in layer 6), while slots 40, 41, 42 on it are empty
 (:action place_at_slot_37
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_37 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_37 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_37 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 38 (in layer 6), while slots 40, 41, 42 on it are empty
 (:action place_at_slot_38
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_38 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_38 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_38 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 39 (in layer 6), while slots 40, 41, 42 on it are empty
 (:action place_at_slot_39
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_2 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_39 ?m) (free_loc_block_40 ?m) (free_loc_block_41 ?m) (free_loc_block_42 ?m))
  :effect (and (loc_block_39 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_39 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 40 (in layer 7)
 (:action place_at_slot_40
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_40 ?m))
  :effect (and (loc_block_40 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_40 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 41 (in layer 7)
 (:action place_at_slot_41
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_41 ?m))
  :effect (and (loc_block_41 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_41 ?m)) (not (base_gripper_2 ?b ?g))))

 ; lay the held block at slot 42 (in layer 7)
 (:action place_at_slot_42
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g) (base_loc_1 ?b ?m) (loc_block_0 ?m ?p) (table_block_0 ?t ?p) (free_loc_block_42 ?m))
  :effect (and (loc_block_42 ?m ?p) (base_gripper_0 ?b ?g)
               (not (loc_block_0 ?m ?p)) (not (free_loc_block_42 ?m)) (not (base_gripper_2 ?b ?g))))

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
)
