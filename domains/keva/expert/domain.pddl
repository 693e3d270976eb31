; Keva planks, hand-written expert model (the STAMP baseline of the LAMP paper): pis on end and
; on edge, stacked pis, the pi tower, the stonehenge, flat towers, stacks, the row, the fort and
; the flat house, built by the Panda from planks lying in the supply.
; WRITTEN BY domains/keva/expert_model.py (python -m lamp_pddl.domains.keva.expert_model); do not edit.
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   gripper_plank_1/2  the open hand at / the hand holding a face grasp (from above a lying plank)
;   gripper_plank_3/4  the open hand at / the hand holding a top grasp (over a standing plank's end)
;   gripper_plank_5/6  the open hand at / the hand holding an edge grasp (over its long edge)
;   table_plank_1    the plank lies flat on the table (the supply, or a slot on the table)
;   table_plank_2    the plank stands on end on the table in the build area
;   table_plank_3    the plank stands on end in a staging corner (on its way to a slot)
;   table_plank_4    the plank stands on its long edge on the table
;   loc_plank_k      the plank is at slot k of the structures about the marker (expert.yaml)
;   t1_t2_0          in none of the pair's regions (table_plank_0: off the table, higher up)
;   free_gripper_plank_k  region k of the hand has room for a plank (2, 4, 6: the hand is empty)
;   free_loc_plank_k      slot k is empty
; A plank comes from the supply (flat on the table at no slot). It is laid flat at its slot in
; one motion from the supply (no "lift" step, so it cannot be let go in mid-air), or stood on
; end in a staging corner, let go, taken again from the top (or over its edge) at once and
; carried to its slot, on end (or on edge). A
; plank is put at a slot while the slots on it are empty (a plank under another is put first, so
; each is put on planks already there) and so are the higher slots near it, which the hand
; would meet; the order is otherwise the planner's choice.
(define (domain keva_expert)
 (:requirements :strips :typing)
 (:types gripper table loc plank)
 (:predicates
  (gripper_plank_0 ?g - gripper ?p - plank) (gripper_plank_1 ?g - gripper ?p - plank) (gripper_plank_2 ?g - gripper ?p - plank)
  (gripper_plank_3 ?g - gripper ?p - plank) (gripper_plank_4 ?g - gripper ?p - plank)
  (gripper_plank_5 ?g - gripper ?p - plank) (gripper_plank_6 ?g - gripper ?p - plank)
  (table_plank_0 ?t - table ?p - plank) (table_plank_1 ?t - table ?p - plank) (table_plank_2 ?t - table ?p - plank)
  (table_plank_3 ?t - table ?p - plank) (table_plank_4 ?t - table ?p - plank)
  (loc_plank_0 ?m - loc ?p - plank) (loc_plank_1 ?m - loc ?p - plank) (loc_plank_2 ?m - loc ?p - plank) (loc_plank_3 ?m - loc ?p - plank) (loc_plank_4 ?m - loc ?p - plank) (loc_plank_5 ?m - loc ?p - plank) (loc_plank_6 ?m - loc ?p - plank) (loc_plank_7 ?m - loc ?p - plank) (loc_plank_8 ?m - loc ?p - plank) (loc_plank_9 ?m - loc ?p - plank) (loc_plank_10 ?m - loc ?p - plank) (loc_plank_11 ?m - loc ?p - plank) (loc_plank_12 ?m - loc ?p - plank) (loc_plank_13 ?m - loc ?p - plank) (loc_plank_14 ?m - loc ?p - plank) (loc_plank_15 ?m - loc ?p - plank) (loc_plank_16 ?m - loc ?p - plank) (loc_plank_17 ?m - loc ?p - plank) (loc_plank_18 ?m - loc ?p - plank) (loc_plank_19 ?m - loc ?p - plank) (loc_plank_20 ?m - loc ?p - plank) (loc_plank_21 ?m - loc ?p - plank) (loc_plank_22 ?m - loc ?p - plank) (loc_plank_23 ?m - loc ?p - plank) (loc_plank_24 ?m - loc ?p - plank) (loc_plank_25 ?m - loc ?p - plank) (loc_plank_26 ?m - loc ?p - plank) (loc_plank_27 ?m - loc ?p - plank) (loc_plank_28 ?m - loc ?p - plank) (loc_plank_29 ?m - loc ?p - plank) (loc_plank_30 ?m - loc ?p - plank) (loc_plank_31 ?m - loc ?p - plank) (loc_plank_32 ?m - loc ?p - plank) (loc_plank_33 ?m - loc ?p - plank) (loc_plank_34 ?m - loc ?p - plank) (loc_plank_35 ?m - loc ?p - plank) (loc_plank_36 ?m - loc ?p - plank) (loc_plank_37 ?m - loc ?p - plank) (loc_plank_38 ?m - loc ?p - plank) (loc_plank_39 ?m - loc ?p - plank) (loc_plank_40 ?m - loc ?p - plank) (loc_plank_41 ?m - loc ?p - plank) (loc_plank_42 ?m - loc ?p - plank) (loc_plank_43 ?m - loc ?p - plank) (loc_plank_44 ?m - loc ?p - plank) (loc_plank_45 ?m - loc ?p - plank) (loc_plank_46 ?m - loc ?p - plank) (loc_plank_47 ?m - loc ?p - plank) (loc_plank_48 ?m - loc ?p - plank) (loc_plank_49 ?m - loc ?p - plank) (loc_plank_50 ?m - loc ?p - plank) (loc_plank_51 ?m - loc ?p - plank) (loc_plank_52 ?m - loc ?p - plank) (loc_plank_53 ?m - loc ?p - plank) (loc_plank_54 ?m - loc ?p - plank) (loc_plank_55 ?m - loc ?p - plank) (loc_plank_56 ?m - loc ?p - plank) (loc_plank_57 ?m - loc ?p - plank) (loc_plank_58 ?m - loc ?p - plank) (loc_plank_59 ?m - loc ?p - plank) (loc_plank_60 ?m - loc ?p - plank) (loc_plank_61 ?m - loc ?p - plank) (loc_plank_62 ?m - loc ?p - plank) (loc_plank_63 ?m - loc ?p - plank) (loc_plank_64 ?m - loc ?p - plank) (loc_plank_65 ?m - loc ?p - plank) (loc_plank_66 ?m - loc ?p - plank) (loc_plank_67 ?m - loc ?p - plank) (loc_plank_68 ?m - loc ?p - plank) (loc_plank_69 ?m - loc ?p - plank) (loc_plank_70 ?m - loc ?p - plank) (loc_plank_71 ?m - loc ?p - plank) (loc_plank_72 ?m - loc ?p - plank) (loc_plank_73 ?m - loc ?p - plank) (loc_plank_74 ?m - loc ?p - plank) (loc_plank_75 ?m - loc ?p - plank) (loc_plank_76 ?m - loc ?p - plank) (loc_plank_77 ?m - loc ?p - plank) (loc_plank_78 ?m - loc ?p - plank) (loc_plank_79 ?m - loc ?p - plank) (loc_plank_80 ?m - loc ?p - plank) (loc_plank_81 ?m - loc ?p - plank) (loc_plank_82 ?m - loc ?p - plank) (loc_plank_83 ?m - loc ?p - plank) (loc_plank_84 ?m - loc ?p - plank) (loc_plank_85 ?m - loc ?p - plank) (loc_plank_86 ?m - loc ?p - plank) (loc_plank_87 ?m - loc ?p - plank) (loc_plank_88 ?m - loc ?p - plank) (loc_plank_89 ?m - loc ?p - plank) (loc_plank_90 ?m - loc ?p - plank) (loc_plank_91 ?m - loc ?p - plank) (loc_plank_92 ?m - loc ?p - plank) (loc_plank_93 ?m - loc ?p - plank) (loc_plank_94 ?m - loc ?p - plank) (loc_plank_95 ?m - loc ?p - plank) (loc_plank_96 ?m - loc ?p - plank) (loc_plank_97 ?m - loc ?p - plank) (loc_plank_98 ?m - loc ?p - plank) (loc_plank_99 ?m - loc ?p - plank) (loc_plank_100 ?m - loc ?p - plank) (loc_plank_101 ?m - loc ?p - plank) (loc_plank_102 ?m - loc ?p - plank) (loc_plank_103 ?m - loc ?p - plank) (loc_plank_104 ?m - loc ?p - plank) (loc_plank_105 ?m - loc ?p - plank) (loc_plank_106 ?m - loc ?p - plank) (loc_plank_107 ?m - loc ?p - plank) (loc_plank_108 ?m - loc ?p - plank) (loc_plank_109 ?m - loc ?p - plank) (loc_plank_110 ?m - loc ?p - plank) (loc_plank_111 ?m - loc ?p - plank) (loc_plank_112 ?m - loc ?p - plank) (loc_plank_113 ?m - loc ?p - plank) (loc_plank_114 ?m - loc ?p - plank) (loc_plank_115 ?m - loc ?p - plank) (loc_plank_116 ?m - loc ?p - plank) (loc_plank_117 ?m - loc ?p - plank) (loc_plank_118 ?m - loc ?p - plank) (loc_plank_119 ?m - loc ?p - plank) (loc_plank_120 ?m - loc ?p - plank)
  (free_gripper_plank_1 ?g - gripper) (free_gripper_plank_2 ?g - gripper) (free_gripper_plank_3 ?g - gripper)
  (free_gripper_plank_4 ?g - gripper) (free_gripper_plank_5 ?g - gripper) (free_gripper_plank_6 ?g - gripper)
  (free_loc_plank_1 ?m - loc) (free_loc_plank_2 ?m - loc) (free_loc_plank_3 ?m - loc) (free_loc_plank_4 ?m - loc) (free_loc_plank_5 ?m - loc) (free_loc_plank_6 ?m - loc) (free_loc_plank_7 ?m - loc) (free_loc_plank_8 ?m - loc) (free_loc_plank_9 ?m - loc) (free_loc_plank_10 ?m - loc) (free_loc_plank_11 ?m - loc) (free_loc_plank_12 ?m - loc) (free_loc_plank_13 ?m - loc) (free_loc_plank_14 ?m - loc) (free_loc_plank_15 ?m - loc) (free_loc_plank_16 ?m - loc) (free_loc_plank_17 ?m - loc) (free_loc_plank_18 ?m - loc) (free_loc_plank_19 ?m - loc) (free_loc_plank_20 ?m - loc) (free_loc_plank_21 ?m - loc) (free_loc_plank_22 ?m - loc) (free_loc_plank_23 ?m - loc) (free_loc_plank_24 ?m - loc) (free_loc_plank_25 ?m - loc) (free_loc_plank_26 ?m - loc) (free_loc_plank_27 ?m - loc) (free_loc_plank_28 ?m - loc) (free_loc_plank_29 ?m - loc) (free_loc_plank_30 ?m - loc) (free_loc_plank_31 ?m - loc) (free_loc_plank_32 ?m - loc) (free_loc_plank_33 ?m - loc) (free_loc_plank_34 ?m - loc) (free_loc_plank_35 ?m - loc) (free_loc_plank_36 ?m - loc) (free_loc_plank_37 ?m - loc) (free_loc_plank_38 ?m - loc) (free_loc_plank_39 ?m - loc) (free_loc_plank_40 ?m - loc) (free_loc_plank_41 ?m - loc) (free_loc_plank_42 ?m - loc) (free_loc_plank_43 ?m - loc) (free_loc_plank_44 ?m - loc) (free_loc_plank_45 ?m - loc) (free_loc_plank_46 ?m - loc) (free_loc_plank_47 ?m - loc) (free_loc_plank_48 ?m - loc) (free_loc_plank_49 ?m - loc) (free_loc_plank_50 ?m - loc) (free_loc_plank_51 ?m - loc) (free_loc_plank_52 ?m - loc) (free_loc_plank_53 ?m - loc) (free_loc_plank_54 ?m - loc) (free_loc_plank_55 ?m - loc) (free_loc_plank_56 ?m - loc) (free_loc_plank_57 ?m - loc) (free_loc_plank_58 ?m - loc) (free_loc_plank_59 ?m - loc) (free_loc_plank_60 ?m - loc) (free_loc_plank_61 ?m - loc) (free_loc_plank_62 ?m - loc) (free_loc_plank_63 ?m - loc) (free_loc_plank_64 ?m - loc) (free_loc_plank_65 ?m - loc) (free_loc_plank_66 ?m - loc) (free_loc_plank_67 ?m - loc) (free_loc_plank_68 ?m - loc) (free_loc_plank_69 ?m - loc) (free_loc_plank_70 ?m - loc) (free_loc_plank_71 ?m - loc) (free_loc_plank_72 ?m - loc) (free_loc_plank_73 ?m - loc) (free_loc_plank_74 ?m - loc) (free_loc_plank_75 ?m - loc) (free_loc_plank_76 ?m - loc) (free_loc_plank_77 ?m - loc) (free_loc_plank_78 ?m - loc) (free_loc_plank_79 ?m - loc) (free_loc_plank_80 ?m - loc) (free_loc_plank_81 ?m - loc) (free_loc_plank_82 ?m - loc) (free_loc_plank_83 ?m - loc) (free_loc_plank_84 ?m - loc) (free_loc_plank_85 ?m - loc) (free_loc_plank_86 ?m - loc) (free_loc_plank_87 ?m - loc) (free_loc_plank_88 ?m - loc) (free_loc_plank_89 ?m - loc) (free_loc_plank_90 ?m - loc) (free_loc_plank_91 ?m - loc) (free_loc_plank_92 ?m - loc) (free_loc_plank_93 ?m - loc) (free_loc_plank_94 ?m - loc) (free_loc_plank_95 ?m - loc) (free_loc_plank_96 ?m - loc) (free_loc_plank_97 ?m - loc) (free_loc_plank_98 ?m - loc) (free_loc_plank_99 ?m - loc) (free_loc_plank_100 ?m - loc) (free_loc_plank_101 ?m - loc) (free_loc_plank_102 ?m - loc) (free_loc_plank_103 ?m - loc) (free_loc_plank_104 ?m - loc) (free_loc_plank_105 ?m - loc) (free_loc_plank_106 ?m - loc) (free_loc_plank_107 ?m - loc) (free_loc_plank_108 ?m - loc) (free_loc_plank_109 ?m - loc) (free_loc_plank_110 ?m - loc) (free_loc_plank_111 ?m - loc) (free_loc_plank_112 ?m - loc) (free_loc_plank_113 ?m - loc) (free_loc_plank_114 ?m - loc) (free_loc_plank_115 ?m - loc) (free_loc_plank_116 ?m - loc) (free_loc_plank_117 ?m - loc) (free_loc_plank_118 ?m - loc) (free_loc_plank_119 ?m - loc) (free_loc_plank_120 ?m - loc))

 ; the empty hand moves to a face grasp of a plank in the supply
 (:action approach_face
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g)
                     (free_gripper_plank_4 ?g) (free_gripper_plank_5 ?g) (free_gripper_plank_6 ?g) (table_plank_1 ?t ?p)
                     (loc_plank_0 ?m ?p))
  :effect (and (gripper_plank_1 ?g ?p) (not (gripper_plank_0 ?g ?p)) (not (free_gripper_plank_1 ?g))))

 ; close the fingers
 (:action grasp_face
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (free_gripper_plank_6 ?g)
                     (table_plank_1 ?t ?p))
  :effect (and (gripper_plank_2 ?g ?p) (free_gripper_plank_1 ?g)
               (not (gripper_plank_1 ?g ?p)) (not (free_gripper_plank_2 ?g))))

 ; carry it from the supply and stand it on end in a staging corner
 (:action stand_in_staging
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_3 ?t ?p) (not (table_plank_1 ?t ?p))))

 ; open the fingers of a face grasp (the plank stands in a staging corner or lies at its slot)
 (:action release_face
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_2 ?g ?p))
  :effect (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (not (gripper_plank_2 ?g ?p)) (not (free_gripper_plank_1 ?g))))

 ; move the open hand away from a face grasp of a plank lying on the table (in the supply or at a slot)
 (:action retreat_face
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (table_plank_1 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p))))

 ; ... or lying at a slot higher up
 (:action retreat_face_high
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (table_plank_0 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p))))

 ; the open hand moves from the face of the plank it stood in a staging corner over its upper end
 ; (there is no retreat from a staged plank: it is taken again at once, so one plank stands there
 ; at a time)
 (:action regrasp_top
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g) (free_gripper_plank_4 ?g)
                     (free_gripper_plank_5 ?g) (free_gripper_plank_6 ?g) (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_3 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p)) (not (free_gripper_plank_3 ?g))))

 ; close the fingers
 (:action grasp_top
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_3 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (free_gripper_plank_6 ?g)
                     (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_4 ?g ?p) (free_gripper_plank_3 ?g)
               (not (gripper_plank_3 ?g ?p)) (not (free_gripper_plank_4 ?g))))

 ; open the fingers of a top grasp (the plank stands at its slot)
 (:action release_top
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_4 ?g ?p))
  :effect (and (gripper_plank_3 ?g ?p) (free_gripper_plank_4 ?g) (not (gripper_plank_4 ?g ?p)) (not (free_gripper_plank_3 ?g))))

 ; move the open hand away from a top grasp
 (:action retreat_top
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_3 ?g ?p) (free_gripper_plank_4 ?g))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_3 ?g) (not (gripper_plank_3 ?g ?p))))

 ; ... or from its face to its long edge, fingers across its thickness (to stand it on edge)
 (:action regrasp_edge
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g) (free_gripper_plank_4 ?g)
                     (free_gripper_plank_5 ?g) (free_gripper_plank_6 ?g) (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_5 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p)) (not (free_gripper_plank_5 ?g))))

 ; close the fingers
 (:action grasp_edge
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_5 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (free_gripper_plank_6 ?g)
                     (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_6 ?g ?p) (free_gripper_plank_5 ?g)
               (not (gripper_plank_5 ?g ?p)) (not (free_gripper_plank_6 ?g))))

 ; open the fingers of an edge grasp (the plank stands on edge at its slot)
 (:action release_edge
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_6 ?g ?p))
  :effect (and (gripper_plank_5 ?g ?p) (free_gripper_plank_6 ?g) (not (gripper_plank_6 ?g ?p)) (not (free_gripper_plank_5 ?g))))

 ; move the open hand away from an edge grasp of a plank standing on edge on the table
 (:action retreat_edge
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_5 ?g ?p) (free_gripper_plank_6 ?g) (table_plank_4 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_5 ?g) (not (gripper_plank_5 ?g ?p))))

 ; ... or higher up
 (:action retreat_edge_high
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_5 ?g ?p) (free_gripper_plank_6 ?g) (table_plank_0 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_5 ?g) (not (gripper_plank_5 ?g ?p))))

 ; carry the plank from the staging corner and stand it on edge at slot 1 (on the table), while slots 3 on it and slots 27 in the hand's way are empty
 (:action edge_at_slot_1
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_6 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_1 ?m) (free_loc_plank_3 ?m) (free_loc_plank_27 ?m))
  :effect (and (loc_plank_1 ?m ?p) (table_plank_4 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_1 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the staging corner and stand it on edge at slot 2 (on the table), while slots 3 on it and slots 27 in the hand's way are empty
 (:action edge_at_slot_2
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_6 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_2 ?m) (free_loc_plank_3 ?m) (free_loc_plank_27 ?m))
  :effect (and (loc_plank_2 ?m ?p) (table_plank_4 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_2 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 3 (at level 1)
 (:action lay_at_slot_3
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_3 ?m))
  :effect (and (loc_plank_3 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_3 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 4 (on the table)
 (:action lay_at_slot_4
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_4 ?m))
  :effect (and (loc_plank_4 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_4 ?m))))

 ; carry the plank from the supply and lay it at slot 5 (on the table)
 (:action lay_at_slot_5
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_5 ?m))
  :effect (and (loc_plank_5 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_5 ?m))))

 ; carry the plank from the supply and lay it at slot 6 (at level 1), while slots 18, 36 on it and slots 7, 8, 9, 10, 11, 21, 23, 24, 25, 37, 38, 39, 40, 52, 53, 55, 56, 57, 58, 59, 69, 70, 71, 72 in the hand's way are empty
 (:action lay_at_slot_6
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_6 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_18 ?m) (free_loc_plank_21 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_36 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m))
  :effect (and (loc_plank_6 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_6 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 7 (at level 3), while slots 21, 37 on it and slots 8, 9, 10, 11, 23, 24, 25, 38, 39, 40, 52, 53, 56, 57, 58, 59, 69, 70, 71, 72 in the hand's way are empty
 (:action lay_at_slot_7
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_21 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m))
  :effect (and (loc_plank_7 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_7 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 8 (at level 5), while slots 23, 38 on it and slots 9, 10, 11, 24, 25, 39, 40, 57, 58, 59 in the hand's way are empty
 (:action lay_at_slot_8
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_8 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_8 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 9 (at level 7), while slots 24, 39 on it and slots 10, 11, 25, 40, 58, 59 in the hand's way are empty
 (:action lay_at_slot_9
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_9 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_9 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 10 (at level 9), while slots 25, 40 on it and slots 11, 59 in the hand's way are empty
 (:action lay_at_slot_10
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_25 ?m) (free_loc_plank_40 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_10 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_10 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 11 (at level 11)
 (:action lay_at_slot_11
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_11 ?m))
  :effect (and (loc_plank_11 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_11 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 12 (on the table), while slots 61 on it and slots 62, 79, 81, 96 in the hand's way are empty
 (:action stand_at_slot_12
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_12 ?m) (free_loc_plank_61 ?m) (free_loc_plank_62 ?m) (free_loc_plank_79 ?m) (free_loc_plank_81 ?m) (free_loc_plank_96 ?m))
  :effect (and (loc_plank_12 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_12 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 13 (on the table), while slots 61 on it and slots 62, 79, 81, 96 in the hand's way are empty
 (:action stand_at_slot_13
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_13 ?m) (free_loc_plank_61 ?m) (free_loc_plank_62 ?m) (free_loc_plank_79 ?m) (free_loc_plank_81 ?m) (free_loc_plank_96 ?m))
  :effect (and (loc_plank_13 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_13 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 14 (on the table), while slots 62 on it and slots 61, 63, 65, 79, 80, 81, 82, 83, 84, 96, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_14
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_14 ?m) (free_loc_plank_61 ?m) (free_loc_plank_62 ?m) (free_loc_plank_63 ?m) (free_loc_plank_65 ?m) (free_loc_plank_79 ?m) (free_loc_plank_80 ?m) (free_loc_plank_81 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_96 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_14 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_14 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the staging corner and stand it on edge at slot 15 (on the table), while slots 6, 16, 17, 27, 31, 54, 62 on it and slots 3, 7, 8, 9, 10, 11, 18, 19, 20, 21, 22, 23, 24, 25, 36, 37, 38, 39, 40, 52, 53, 55, 56, 57, 58, 59, 61, 64, 65, 69, 70, 71, 72, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 88, 89, 92, 96, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action edge_at_slot_15
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_6 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_15 ?m) (free_loc_plank_3 ?m) (free_loc_plank_6 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_16 ?m) (free_loc_plank_17 ?m) (free_loc_plank_18 ?m) (free_loc_plank_19 ?m) (free_loc_plank_20 ?m) (free_loc_plank_21 ?m) (free_loc_plank_22 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_27 ?m) (free_loc_plank_31 ?m) (free_loc_plank_36 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_54 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_61 ?m) (free_loc_plank_62 ?m) (free_loc_plank_64 ?m) (free_loc_plank_65 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_74 ?m) (free_loc_plank_75 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_79 ?m) (free_loc_plank_80 ?m) (free_loc_plank_81 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_88 ?m) (free_loc_plank_89 ?m) (free_loc_plank_92 ?m) (free_loc_plank_96 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_15 ?m ?p) (table_plank_4 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_15 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 15 (on the table), while slots 6, 16, 17, 27, 31, 54, 62 on it and slots 3, 7, 8, 9, 10, 11, 18, 19, 20, 21, 22, 23, 24, 25, 36, 37, 38, 39, 40, 52, 53, 55, 56, 57, 58, 59, 61, 64, 65, 69, 70, 71, 72, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 88, 89, 92, 96, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_15
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_15 ?m) (free_loc_plank_3 ?m) (free_loc_plank_6 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_16 ?m) (free_loc_plank_17 ?m) (free_loc_plank_18 ?m) (free_loc_plank_19 ?m) (free_loc_plank_20 ?m) (free_loc_plank_21 ?m) (free_loc_plank_22 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_27 ?m) (free_loc_plank_31 ?m) (free_loc_plank_36 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_54 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_61 ?m) (free_loc_plank_62 ?m) (free_loc_plank_64 ?m) (free_loc_plank_65 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_74 ?m) (free_loc_plank_75 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_79 ?m) (free_loc_plank_80 ?m) (free_loc_plank_81 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_88 ?m) (free_loc_plank_89 ?m) (free_loc_plank_92 ?m) (free_loc_plank_96 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_15 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_15 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 15 (on the table), while slots 6, 16, 17, 27, 31, 54, 62 on it and slots 3, 7, 8, 9, 10, 11, 18, 19, 20, 21, 22, 23, 24, 25, 36, 37, 38, 39, 40, 52, 53, 55, 56, 57, 58, 59, 61, 64, 65, 69, 70, 71, 72, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 88, 89, 92, 96, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_15
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_15 ?m) (free_loc_plank_3 ?m) (free_loc_plank_6 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_16 ?m) (free_loc_plank_17 ?m) (free_loc_plank_18 ?m) (free_loc_plank_19 ?m) (free_loc_plank_20 ?m) (free_loc_plank_21 ?m) (free_loc_plank_22 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_27 ?m) (free_loc_plank_31 ?m) (free_loc_plank_36 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_54 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_61 ?m) (free_loc_plank_62 ?m) (free_loc_plank_64 ?m) (free_loc_plank_65 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_74 ?m) (free_loc_plank_75 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_79 ?m) (free_loc_plank_80 ?m) (free_loc_plank_81 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_88 ?m) (free_loc_plank_89 ?m) (free_loc_plank_92 ?m) (free_loc_plank_96 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_15 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_15 ?m))))

 ; carry the plank from the supply and lay it at slot 16 (at level 1), while slots 18 on it and slots 19, 21, 22 in the hand's way are empty
 (:action lay_at_slot_16
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_16 ?m) (free_loc_plank_18 ?m) (free_loc_plank_19 ?m) (free_loc_plank_21 ?m) (free_loc_plank_22 ?m))
  :effect (and (loc_plank_16 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_16 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 17 (at level 1), while slots 18 on it and slots 20, 21 in the hand's way are empty
 (:action lay_at_slot_17
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_17 ?m) (free_loc_plank_18 ?m) (free_loc_plank_20 ?m) (free_loc_plank_21 ?m))
  :effect (and (loc_plank_17 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_17 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 18 (at level 2), while slots 7, 19, 20, 55 on it and slots 8, 9, 10, 11, 21, 22, 23, 24, 25, 37, 38, 39, 40, 52, 53, 56, 57, 58, 59, 69, 70, 71, 72, 76, 77, 78 in the hand's way are empty
 (:action lay_at_slot_18
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_18 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_19 ?m) (free_loc_plank_20 ?m) (free_loc_plank_21 ?m) (free_loc_plank_22 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_18 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_18 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 19 (at level 3), while slots 21 on it and slots 22 in the hand's way are empty
 (:action lay_at_slot_19
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_19 ?m) (free_loc_plank_21 ?m) (free_loc_plank_22 ?m))
  :effect (and (loc_plank_19 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_19 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 20 (at level 3), while slots 21 on it are empty
 (:action lay_at_slot_20
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_20 ?m) (free_loc_plank_21 ?m))
  :effect (and (loc_plank_20 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_20 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 21 (at level 4), while slots 8, 22, 56 on it and slots 9, 10, 11, 23, 24, 25, 38, 39, 40, 57, 58, 59 in the hand's way are empty
 (:action lay_at_slot_21
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_21 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_22 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_21 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_21 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 22 (at level 5)
 (:action lay_at_slot_22
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_22 ?m))
  :effect (and (loc_plank_22 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_22 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 23 (at level 6), while slots 9, 57 on it and slots 10, 11, 24, 25, 39, 40, 58, 59 in the hand's way are empty
 (:action lay_at_slot_23
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_23 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_23 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_23 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 24 (at level 8), while slots 10, 58 on it and slots 11, 25, 40, 59 in the hand's way are empty
 (:action lay_at_slot_24
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_24 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_25 ?m) (free_loc_plank_40 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_24 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_24 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 25 (at level 10), while slots 11, 59 on it are empty
 (:action lay_at_slot_25
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_25 ?m) (free_loc_plank_11 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_25 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_25 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the staging corner and stand it on edge at slot 26 (on the table), while slots 27 on it and slots 3 in the hand's way are empty
 (:action edge_at_slot_26
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_6 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_26 ?m) (free_loc_plank_3 ?m) (free_loc_plank_27 ?m))
  :effect (and (loc_plank_26 ?m ?p) (table_plank_4 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_26 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 27 (at level 1)
 (:action lay_at_slot_27
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_27 ?m))
  :effect (and (loc_plank_27 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_27 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 28 (on the table)
 (:action lay_at_slot_28
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_28 ?m))
  :effect (and (loc_plank_28 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_28 ?m))))

 ; carry the plank on end from the staging corner and stand it at slot 29 (on the table), while slots 63 on it and slots 62 in the hand's way are empty
 (:action stand_at_slot_29
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_29 ?m) (free_loc_plank_62 ?m) (free_loc_plank_63 ?m))
  :effect (and (loc_plank_29 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_29 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 30 (on the table), while slots 64 on it and slots 62 in the hand's way are empty
 (:action stand_at_slot_30
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_30 ?m) (free_loc_plank_62 ?m) (free_loc_plank_64 ?m))
  :effect (and (loc_plank_30 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_30 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 31 (at level 1)
 (:action lay_at_slot_31
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_31 ?m))
  :effect (and (loc_plank_31 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_31 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 32 (on the table)
 (:action lay_at_slot_32
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_32 ?m))
  :effect (and (loc_plank_32 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_32 ?m))))

 ; carry the plank from the supply and lay it at slot 33 (on the table), while slots 31 on it and slots 89 in the hand's way are empty
 (:action lay_at_slot_33
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_33 ?m) (free_loc_plank_31 ?m) (free_loc_plank_89 ?m))
  :effect (and (loc_plank_33 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_33 ?m))))

 ; carry the plank from the supply and lay it at slot 34 (on the table)
 (:action lay_at_slot_34
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_34 ?m))
  :effect (and (loc_plank_34 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_34 ?m))))

 ; carry the plank from the supply and lay it at slot 35 (on the table), while slots 6, 54 on it and slots 7, 8, 9, 10, 11, 18, 21, 23, 24, 25, 36, 37, 38, 39, 40, 52, 53, 55, 56, 57, 58, 59, 69, 70, 71, 72, 74, 75, 76, 77, 78, 88, 92 in the hand's way are empty
 (:action lay_at_slot_35
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_35 ?m) (free_loc_plank_6 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_18 ?m) (free_loc_plank_21 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_36 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_54 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_74 ?m) (free_loc_plank_75 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_88 ?m) (free_loc_plank_92 ?m))
  :effect (and (loc_plank_35 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_35 ?m))))

 ; carry the plank from the supply and lay it at slot 36 (at level 2), while slots 7, 55 on it and slots 8, 9, 10, 11, 21, 23, 24, 25, 37, 38, 39, 40, 52, 53, 56, 57, 58, 59, 69, 70, 71, 72, 76, 77, 78 in the hand's way are empty
 (:action lay_at_slot_36
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_36 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_21 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_36 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_36 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 37 (at level 4), while slots 8, 56 on it and slots 9, 10, 11, 23, 24, 25, 38, 39, 40, 57, 58, 59 in the hand's way are empty
 (:action lay_at_slot_37
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_37 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_37 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_37 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 38 (at level 6), while slots 9, 57 on it and slots 10, 11, 24, 25, 39, 40, 58, 59 in the hand's way are empty
 (:action lay_at_slot_38
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_38 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_38 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_38 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 39 (at level 8), while slots 10, 58 on it and slots 11, 25, 40, 59 in the hand's way are empty
 (:action lay_at_slot_39
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_39 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_25 ?m) (free_loc_plank_40 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_39 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_39 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 40 (at level 10), while slots 11, 59 on it are empty
 (:action lay_at_slot_40
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_40 ?m) (free_loc_plank_11 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_40 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_40 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 41 (on the table), while slots 65 on it and slots 62, 80, 82, 83, 84, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_41
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_41 ?m) (free_loc_plank_62 ?m) (free_loc_plank_65 ?m) (free_loc_plank_80 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_41 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_41 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 42 (on the table), while slots 65 on it and slots 62, 80, 82, 83, 84, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_42
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_42 ?m) (free_loc_plank_62 ?m) (free_loc_plank_65 ?m) (free_loc_plank_80 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_42 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_42 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 43 (on the table), while slots 63 on it and slots 66 in the hand's way are empty
 (:action stand_at_slot_43
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_43 ?m) (free_loc_plank_63 ?m) (free_loc_plank_66 ?m))
  :effect (and (loc_plank_43 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_43 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 44 (on the table), while slots 64 on it and slots 67 in the hand's way are empty
 (:action stand_at_slot_44
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_44 ?m) (free_loc_plank_64 ?m) (free_loc_plank_67 ?m))
  :effect (and (loc_plank_44 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_44 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 45 (on the table)
 (:action lay_at_slot_45
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_45 ?m))
  :effect (and (loc_plank_45 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_45 ?m))))

 ; carry the plank on end from the staging corner and stand it at slot 46 (on the table), while slots 66 on it and slots 63 in the hand's way are empty
 (:action stand_at_slot_46
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_46 ?m) (free_loc_plank_63 ?m) (free_loc_plank_66 ?m))
  :effect (and (loc_plank_46 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_46 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 47 (on the table), while slots 67 on it and slots 64 in the hand's way are empty
 (:action stand_at_slot_47
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_47 ?m) (free_loc_plank_64 ?m) (free_loc_plank_67 ?m))
  :effect (and (loc_plank_47 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_47 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 48 (on the table), while slots 66 on it and slots 68 in the hand's way are empty
 (:action stand_at_slot_48
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_48 ?m) (free_loc_plank_66 ?m) (free_loc_plank_68 ?m))
  :effect (and (loc_plank_48 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_48 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 49 (on the table), while slots 67 on it and slots 68 in the hand's way are empty
 (:action stand_at_slot_49
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_49 ?m) (free_loc_plank_67 ?m) (free_loc_plank_68 ?m))
  :effect (and (loc_plank_49 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_49 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 50 (on the table), while slots 68 on it and slots 66 in the hand's way are empty
 (:action stand_at_slot_50
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_50 ?m) (free_loc_plank_66 ?m) (free_loc_plank_68 ?m))
  :effect (and (loc_plank_50 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_50 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 51 (on the table), while slots 68 on it and slots 67 in the hand's way are empty
 (:action stand_at_slot_51
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_51 ?m) (free_loc_plank_67 ?m) (free_loc_plank_68 ?m))
  :effect (and (loc_plank_51 ?m ?p) (table_plank_2 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_51 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 52 (at level 5), while slots 70, 72 on it and slots 53, 78 in the hand's way are empty
 (:action lay_at_slot_52
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_70 ?m) (free_loc_plank_72 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_52 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_52 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 53 (at level 7)
 (:action lay_at_slot_53
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_53 ?m))
  :effect (and (loc_plank_53 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_53 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 54 (at level 1), while slots 18, 36 on it and slots 7, 8, 9, 10, 11, 21, 23, 24, 25, 37, 38, 39, 40, 52, 53, 55, 56, 57, 58, 59, 69, 70, 71, 72, 76, 77, 78, 88, 92 in the hand's way are empty
 (:action lay_at_slot_54
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_54 ?m) (free_loc_plank_7 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_18 ?m) (free_loc_plank_21 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_36 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_55 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_88 ?m) (free_loc_plank_92 ?m))
  :effect (and (loc_plank_54 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_54 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 55 (at level 3), while slots 21, 37, 69, 71 on it and slots 8, 9, 10, 11, 23, 24, 25, 38, 39, 40, 52, 53, 56, 57, 58, 59, 70, 72, 77, 78 in the hand's way are empty
 (:action lay_at_slot_55
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_55 ?m) (free_loc_plank_8 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_21 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_37 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_56 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_55 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_55 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 56 (at level 5), while slots 23, 38 on it and slots 9, 10, 11, 24, 25, 39, 40, 57, 58, 59 in the hand's way are empty
 (:action lay_at_slot_56
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_56 ?m) (free_loc_plank_9 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_23 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_38 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_57 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_56 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_56 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 57 (at level 7), while slots 24, 39 on it and slots 10, 11, 25, 40, 58, 59 in the hand's way are empty
 (:action lay_at_slot_57
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_57 ?m) (free_loc_plank_10 ?m) (free_loc_plank_11 ?m) (free_loc_plank_24 ?m) (free_loc_plank_25 ?m) (free_loc_plank_39 ?m) (free_loc_plank_40 ?m) (free_loc_plank_58 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_57 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_57 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 58 (at level 9), while slots 25, 40 on it and slots 11, 59 in the hand's way are empty
 (:action lay_at_slot_58
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_58 ?m) (free_loc_plank_11 ?m) (free_loc_plank_25 ?m) (free_loc_plank_40 ?m) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_58 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_58 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 59 (at level 11)
 (:action lay_at_slot_59
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_59 ?m))
  :effect (and (loc_plank_59 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_59 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 60 (on the table)
 (:action lay_at_slot_60
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_60 ?m))
  :effect (and (loc_plank_60 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_60 ?m))))

 ; carry the plank from the supply and lay it at slot 61 (at level 1), while slots 79 on it and slots 81, 96 in the hand's way are empty
 (:action lay_at_slot_61
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_61 ?m) (free_loc_plank_79 ?m) (free_loc_plank_81 ?m) (free_loc_plank_96 ?m))
  :effect (and (loc_plank_61 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_61 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 62 (at level 1), while slots 80, 81, 82 on it and slots 79, 83, 84, 96, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_62
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_62 ?m) (free_loc_plank_79 ?m) (free_loc_plank_80 ?m) (free_loc_plank_81 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_96 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_62 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_62 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 63 (at level 1)
 (:action lay_at_slot_63
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_63 ?m))
  :effect (and (loc_plank_63 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_63 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 64 (at level 1)
 (:action lay_at_slot_64
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_64 ?m))
  :effect (and (loc_plank_64 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_64 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 65 (at level 1), while slots 83, 84 on it and slots 80, 82, 97, 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_65
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_65 ?m) (free_loc_plank_80 ?m) (free_loc_plank_82 ?m) (free_loc_plank_83 ?m) (free_loc_plank_84 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_65 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_65 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 66 (at level 1)
 (:action lay_at_slot_66
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_66 ?m))
  :effect (and (loc_plank_66 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_66 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 67 (at level 1)
 (:action lay_at_slot_67
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_67 ?m))
  :effect (and (loc_plank_67 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_67 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 68 (at level 1)
 (:action lay_at_slot_68
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_68 ?m))
  :effect (and (loc_plank_68 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_68 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 69 (at level 4), while slots 52, 77 on it and slots 53, 70, 72, 78 in the hand's way are empty
 (:action lay_at_slot_69
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_69 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_70 ?m) (free_loc_plank_72 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_69 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_69 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 70 (at level 6), while slots 53, 78 on it are empty
 (:action lay_at_slot_70
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_70 ?m) (free_loc_plank_53 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_70 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_70 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 71 (at level 4), while slots 52, 77 on it and slots 53, 70, 72, 78 in the hand's way are empty
 (:action lay_at_slot_71
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_71 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_70 ?m) (free_loc_plank_72 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_71 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_71 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 72 (at level 6), while slots 53, 78 on it are empty
 (:action lay_at_slot_72
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_72 ?m) (free_loc_plank_53 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_72 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_72 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 73 (on the table)
 (:action lay_at_slot_73
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_73 ?m))
  :effect (and (loc_plank_73 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_73 ?m))))

 ; carry the plank from the supply and lay it at slot 74 (at level 1)
 (:action lay_at_slot_74
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_74 ?m))
  :effect (and (loc_plank_74 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_74 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 75 (at level 1), while slots 88, 92 on it and slots 18, 36, 52, 53, 55, 69, 70, 71, 72, 76, 77, 78, 95 in the hand's way are empty
 (:action lay_at_slot_75
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_75 ?m) (free_loc_plank_18 ?m) (free_loc_plank_36 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_55 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_88 ?m) (free_loc_plank_92 ?m) (free_loc_plank_95 ?m))
  :effect (and (loc_plank_75 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_75 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 76 (at level 3), while slots 69, 71 on it and slots 52, 53, 70, 72, 77, 78 in the hand's way are empty
 (:action lay_at_slot_76
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_76 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_76 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_76 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 77 (at level 5), while slots 70, 72 on it and slots 53, 78 in the hand's way are empty
 (:action lay_at_slot_77
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_77 ?m) (free_loc_plank_53 ?m) (free_loc_plank_70 ?m) (free_loc_plank_72 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_77 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_77 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 78 (at level 7)
 (:action lay_at_slot_78
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_78 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_78 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 79 (at level 2), while slots 96 on it are empty
 (:action stand_at_slot_79
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_79 ?m) (free_loc_plank_96 ?m))
  :effect (and (loc_plank_79 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_79 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 80 (at level 2), while slots 97 on it and slots 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_80
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_80 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_80 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_80 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 81 (at level 2), while slots 96 on it are empty
 (:action stand_at_slot_81
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_81 ?m) (free_loc_plank_96 ?m))
  :effect (and (loc_plank_81 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_81 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 82 (at level 2), while slots 97 on it and slots 98, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_82
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_82 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_82 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_82 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 83 (at level 2), while slots 98 on it and slots 97, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_83
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_83 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_83 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_83 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 84 (at level 2), while slots 98 on it and slots 97, 100, 101, 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_84
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_84 ?m) (free_loc_plank_97 ?m) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_84 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_84 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 85 (on the table), while slots 74, 93 on it and slots 54, 99 in the hand's way are empty
 (:action lay_at_slot_85
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_85 ?m) (free_loc_plank_54 ?m) (free_loc_plank_74 ?m) (free_loc_plank_93 ?m) (free_loc_plank_99 ?m))
  :effect (and (loc_plank_85 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_85 ?m))))

 ; carry the plank from the supply and lay it at slot 86 (on the table), while slots 74, 93 on it and slots 54, 99 in the hand's way are empty
 (:action lay_at_slot_86
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_86 ?m) (free_loc_plank_54 ?m) (free_loc_plank_74 ?m) (free_loc_plank_93 ?m) (free_loc_plank_99 ?m))
  :effect (and (loc_plank_86 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_86 ?m))))

 ; carry the plank from the supply and lay it at slot 87 (on the table), while slots 75, 89, 94 on it and slots 18, 31, 36, 52, 53, 54, 55, 69, 70, 71, 72, 76, 77, 78, 88, 92, 95 in the hand's way are empty
 (:action lay_at_slot_87
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_87 ?m) (free_loc_plank_18 ?m) (free_loc_plank_31 ?m) (free_loc_plank_36 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_54 ?m) (free_loc_plank_55 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_75 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_88 ?m) (free_loc_plank_89 ?m) (free_loc_plank_92 ?m) (free_loc_plank_94 ?m) (free_loc_plank_95 ?m))
  :effect (and (loc_plank_87 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_87 ?m))))

 ; carry the plank from the supply and lay it at slot 88 (at level 2), while slots 76, 95 on it and slots 52, 53, 55, 69, 70, 71, 72, 77, 78 in the hand's way are empty
 (:action lay_at_slot_88
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_88 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_55 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_95 ?m))
  :effect (and (loc_plank_88 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_88 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 89 (at level 1)
 (:action lay_at_slot_89
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_89 ?m))
  :effect (and (loc_plank_89 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_89 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 90 (on the table), while slots 89 on it and slots 31 in the hand's way are empty
 (:action lay_at_slot_90
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_90 ?m) (free_loc_plank_31 ?m) (free_loc_plank_89 ?m))
  :effect (and (loc_plank_90 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_90 ?m))))

 ; carry the plank from the supply and lay it at slot 91 (on the table), while slots 75, 94 on it and slots 18, 36, 52, 53, 54, 55, 69, 70, 71, 72, 76, 77, 78, 88, 92, 95 in the hand's way are empty
 (:action lay_at_slot_91
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_91 ?m) (free_loc_plank_18 ?m) (free_loc_plank_36 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_54 ?m) (free_loc_plank_55 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_75 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_88 ?m) (free_loc_plank_92 ?m) (free_loc_plank_94 ?m) (free_loc_plank_95 ?m))
  :effect (and (loc_plank_91 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_91 ?m))))

 ; carry the plank from the supply and lay it at slot 92 (at level 2), while slots 76, 95 on it and slots 52, 53, 55, 69, 70, 71, 72, 77, 78 in the hand's way are empty
 (:action lay_at_slot_92
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_92 ?m) (free_loc_plank_52 ?m) (free_loc_plank_53 ?m) (free_loc_plank_55 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_95 ?m))
  :effect (and (loc_plank_92 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_92 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 93 (at level 1)
 (:action lay_at_slot_93
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_93 ?m))
  :effect (and (loc_plank_93 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_93 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 94 (at level 1), while slots 88, 92 on it and slots 69, 70, 71, 72, 76, 77, 78, 95 in the hand's way are empty
 (:action lay_at_slot_94
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_94 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_76 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m) (free_loc_plank_88 ?m) (free_loc_plank_92 ?m) (free_loc_plank_95 ?m))
  :effect (and (loc_plank_94 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_94 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 95 (at level 3), while slots 69, 70, 71, 72, 77, 78 in the hand's way are empty
 (:action lay_at_slot_95
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_95 ?m) (free_loc_plank_69 ?m) (free_loc_plank_70 ?m) (free_loc_plank_71 ?m) (free_loc_plank_72 ?m) (free_loc_plank_77 ?m) (free_loc_plank_78 ?m))
  :effect (and (loc_plank_95 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_95 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 96 (at level 3)
 (:action lay_at_slot_96
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_96 ?m))
  :effect (and (loc_plank_96 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_96 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 97 (at level 3), while slots 100, 101 on it and slots 102, 103, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_97
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_97 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_97 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_97 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 98 (at level 3), while slots 102, 103 on it and slots 100, 101, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_98
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_98 ?m) (free_loc_plank_100 ?m) (free_loc_plank_101 ?m) (free_loc_plank_102 ?m) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_98 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_98 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 99 (at level 1)
 (:action lay_at_slot_99
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_99 ?m))
  :effect (and (loc_plank_99 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_99 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 100 (at level 4), while slots 107 on it and slots 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_100
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_100 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_100 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_100 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 101 (at level 4), while slots 107 on it and slots 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_101
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_101 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_101 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_101 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 102 (at level 4), while slots 108 on it and slots 107, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_102
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_102 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_102 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_102 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 103 (at level 4), while slots 108 on it and slots 107, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_103
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_103 ?m) (free_loc_plank_107 ?m) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_103 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_103 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 104 (on the table), while slots 99, 106 on it and slots 93 in the hand's way are empty
 (:action lay_at_slot_104
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_104 ?m) (free_loc_plank_93 ?m) (free_loc_plank_99 ?m) (free_loc_plank_106 ?m))
  :effect (and (loc_plank_104 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_104 ?m))))

 ; carry the plank from the supply and lay it at slot 105 (on the table), while slots 99, 106 on it and slots 93 in the hand's way are empty
 (:action lay_at_slot_105
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_105 ?m) (free_loc_plank_93 ?m) (free_loc_plank_99 ?m) (free_loc_plank_106 ?m))
  :effect (and (loc_plank_105 ?m ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_105 ?m))))

 ; carry the plank from the supply and lay it at slot 106 (at level 1)
 (:action lay_at_slot_106
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_106 ?m))
  :effect (and (loc_plank_106 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_106 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 107 (at level 5), while slots 109, 110 on it and slots 111, 112, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_107
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_107 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_107 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_107 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 108 (at level 5), while slots 111, 112 on it and slots 109, 110, 113, 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_108
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_108 ?m) (free_loc_plank_109 ?m) (free_loc_plank_110 ?m) (free_loc_plank_111 ?m) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_108 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_108 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 109 (at level 6), while slots 113 on it and slots 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_109
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_109 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_109 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_109 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 110 (at level 6), while slots 113 on it and slots 114, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_110
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_110 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_110 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_110 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 111 (at level 6), while slots 114 on it and slots 113, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_111
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_111 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_111 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_111 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 112 (at level 6), while slots 114 on it and slots 113, 115, 116, 117, 118, 119, 120 in the hand's way are empty
 (:action stand_at_slot_112
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_112 ?m) (free_loc_plank_113 ?m) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_112 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_112 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 113 (at level 7), while slots 115, 116 on it and slots 117, 118, 119, 120 in the hand's way are empty
 (:action lay_at_slot_113
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_113 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_113 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_113 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 114 (at level 7), while slots 117, 118 on it and slots 115, 116, 119, 120 in the hand's way are empty
 (:action lay_at_slot_114
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_114 ?m) (free_loc_plank_115 ?m) (free_loc_plank_116 ?m) (free_loc_plank_117 ?m) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_114 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_114 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 115 (at level 8), while slots 119 on it and slots 120 in the hand's way are empty
 (:action stand_at_slot_115
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_115 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_115 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_115 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 116 (at level 8), while slots 119 on it and slots 120 in the hand's way are empty
 (:action stand_at_slot_116
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_116 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_116 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_116 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 117 (at level 8), while slots 120 on it and slots 119 in the hand's way are empty
 (:action stand_at_slot_117
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_117 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_117 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_117 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank on end from the staging corner and stand it at slot 118 (at level 8), while slots 120 on it and slots 119 in the hand's way are empty
 (:action stand_at_slot_118
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_4 ?g ?p) (table_plank_3 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_118 ?m) (free_loc_plank_119 ?m) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_118 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_118 ?m)) (not (table_plank_3 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 119 (at level 9)
 (:action lay_at_slot_119
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_119 ?m))
  :effect (and (loc_plank_119 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_119 ?m)) (not (table_plank_1 ?t ?p))))

 ; carry the plank from the supply and lay it at slot 120 (at level 9)
 (:action lay_at_slot_120
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p) (free_loc_plank_120 ?m))
  :effect (and (loc_plank_120 ?m ?p) (table_plank_0 ?t ?p)
               (not (loc_plank_0 ?m ?p)) (not (free_loc_plank_120 ?m)) (not (table_plank_1 ?t ?p))))
)
