# Suite spec of the household tasks (PR2-style right arm). coactive_make_tasks turns it into
# tasks/household/*.yaml (start configurations solved by IK, goals checked); see tasks/README.md.
# Frame: base_link (0.051 m above the floor, x forward, z up); the floor is at z = -0.051. Tables are slabs
# (legs not modelled) whose tops are at z = 0.70 (0.75 m above the floor). Layout changes of issue 12 (results/eval/analysis.md): the
# living room's glass table and the office laptop moved so that an acceptable carry exists.
setting: household
robot:
  name: pr2
  arm: right
  urdf: urdf/pr2.urdf
  base: base_link
  tip: r_gripper_tool_frame
  home: [-0.3, 0.3, -1.5, -1.2, 0.0, -0.6, 0.0]   # arm forward, elbow out: start configurations stay close to it
lift: 0.02
pour_clearance: 0.04
insert_clearance: 0.015
grasps:
  # Side grasp: the gripper approaches horizontally (tool x), the object's centre at the tool frame between the
  # fingertips, its axis along tool z.
  side: {rpy: [0, 0, 0]}
  # Top grasp: the gripper points down (tool x = -world z) and pinches the top 2 cm of the object.
  top: {rpy: [0, -1.5707963267949, 0], position: [-0.02, 0, 0], half_height_along: [1, 0, 0]}
held_objects:
  cup_of_water: {type: cup, shape: {type: cylinder, dimensions: [0.04, 0.10]}, attributes: [liquid], grasp: top}
  hot_coffee: {type: hot_coffee, shape: {type: cylinder, dimensions: [0.045, 0.10]}, attributes: [hot, liquid], grasp: top}
  water_bottle: {type: bottle, shape: {type: cylinder, dimensions: [0.035, 0.22]}, attributes: [liquid], grasp: top}
  flower_vase: {type: flower_vase, shape: {type: cylinder, dimensions: [0.05, 0.22]}, attributes: [fragile, liquid], grasp: top}
  cereal_box: {type: cereal_box, shape: {type: box, dimensions: [0.19, 0.07, 0.27]}, attributes: [], grasp: top}
  pen: {type: pen, shape: {type: cylinder, dimensions: [0.006, 0.14]}, attributes: [sharp], grasp: top}
  knife_upright: {type: knife, shape: {type: box, dimensions: [0.02, 0.03, 0.25]}, attributes: [sharp], grasp: top}
  bowl_of_water: {type: bowl_of_water, shape: {type: cylinder, dimensions: [0.08, 0.07]}, attributes: [liquid], grasp: top}
  bowl: {type: bowl, shape: {type: cylinder, dimensions: [0.08, 0.07]}, attributes: [fragile], grasp: top}
  tomatoes: {type: tomatoes, shape: {type: box, dimensions: [0.16, 0.12, 0.08]}, attributes: [fragile], grasp: top}
  egg_carton: {type: egg_carton, shape: {type: box, dimensions: [0.30, 0.11, 0.07]}, attributes: [fragile], grasp: top}
  heavy_metal_box: {type: heavy_metal_box, shape: {type: box, dimensions: [0.18, 0.14, 0.10]}, attributes: [heavy], grasp: top}
  knife: {type: knife, shape: {type: box, dimensions: [0.25, 0.03, 0.02]}, attributes: [sharp], grasp: top}
environments:
  # A kitchen counter: a cook at its right end, a hot stove and pot behind the pick-up area, a glass mixing bowl
  # and a tablet in the middle, toaster, knife block and fruit basket on the left.
  kitchen:
    objects:
      - {id: counter, type: table, shape: {type: box, dimensions: [0.70, 1.80, 0.04]}, pose: {position: [0.70, -0.15, 0.68]}, table: true}
      - {id: cook, type: human, shape: {type: cylinder, dimensions: [0.20, 1.70]}, pose: {position: [0.55, -1.55, 0.80]}, human: true}
      - {id: stove, type: stove, shape: {type: box, dimensions: [0.30, 0.40, 0.02]}, pose: {position: [0.88, -0.75, 0.71]}, attributes: [hot]}
      - {id: pot, type: pot, shape: {type: cylinder, dimensions: [0.10, 0.14]}, pose: {position: [0.88, -0.75, 0.79]}, attributes: [hot, liquid]}
      - {id: mixing_bowl, type: bowl, shape: {type: cylinder, dimensions: [0.11, 0.09]}, pose: {position: [0.60, -0.17, 0.745]}, attributes: [fragile]}
      - {id: tablet, type: tablet, shape: {type: box, dimensions: [0.18, 0.25, 0.01]}, pose: {position: [0.88, -0.17, 0.705]}, attributes: [electronic]}
      - {id: toaster, type: toaster, shape: {type: box, dimensions: [0.15, 0.26, 0.18]}, pose: {position: [0.93, 0.45, 0.79]}, attributes: [electronic, hot]}
      - {id: knife_block, type: knife_block, shape: {type: box, dimensions: [0.10, 0.14, 0.14]}, pose: {position: [0.68, 0.42, 0.77]}, attributes: [sharp]}
      - {id: fruit_basket, type: basket, shape: {type: box, dimensions: [0.18, 0.14, 0.10]}, pose: {position: [0.50, 0.34, 0.75]}}
      - {id: target_mug, type: cup, shape: {type: cylinder, dimensions: [0.045, 0.10]}, pose: {position: [0.70, 0.12, 0.75]}}
  # A dining table: one diner across, one at the right end; plates, a wine glass, a pot of soup and a candle.
  dining:
    objects:
      - {id: dining_table, type: table, shape: {type: box, dimensions: [0.80, 1.60, 0.04]}, pose: {position: [0.75, -0.15, 0.68]}, table: true}
      - {id: diner, type: human, shape: {type: cylinder, dimensions: [0.22, 1.25]}, pose: {position: [1.50, -0.15, 0.574]}, human: true}
      - {id: diner_end, type: human, shape: {type: cylinder, dimensions: [0.22, 1.25]}, pose: {position: [0.75, -1.45, 0.574]}, human: true}
      - {id: plate_far, type: plate, shape: {type: cylinder, dimensions: [0.12, 0.02]}, pose: {position: [0.98, -0.15, 0.71]}, attributes: [fragile]}
      - {id: plate_end, type: plate, shape: {type: cylinder, dimensions: [0.12, 0.02]}, pose: {position: [0.80, -0.78, 0.71]}, attributes: [fragile]}
      - {id: wine_glass, type: glass, shape: {type: cylinder, dimensions: [0.035, 0.18]}, pose: {position: [0.92, 0.22, 0.79]}, attributes: [fragile, liquid]}
      - {id: target_cup, type: cup, shape: {type: cylinder, dimensions: [0.04, 0.10]}, pose: {position: [0.66, 0.16, 0.75]}}
      - {id: soup_pot, type: pot, shape: {type: cylinder, dimensions: [0.11, 0.15]}, pose: {position: [0.96, -0.50, 0.775]}, attributes: [hot, liquid]}
      - {id: candle, type: candle, shape: {type: cylinder, dimensions: [0.03, 0.15]}, pose: {position: [0.62, -0.20, 0.775]}, attributes: [hot]}
      - {id: cutlery_holder, type: holder, shape: {type: cylinder, dimensions: [0.05, 0.12]}, pose: {position: [0.52, 0.38, 0.76]}}
  # A living room: pick-up on a sideboard, a glass table with a laptop on its far half between (at the sideboard's
  # height, filling the gap, its front edge 0.2 m behind theirs: a lane for what must not pass over it), a side table with a
  # lamp, a plant and a storage box; a person on the sofa to the right; a TV across the room.
  living_room:
    objects:
      - {id: sideboard, type: table, shape: {type: box, dimensions: [0.55, 0.50, 0.04]}, pose: {position: [0.62, -0.60, 0.68]}, table: true}
      - {id: glass_table, type: glass_table, shape: {type: box, dimensions: [0.42, 0.445, 0.02]}, pose: {position: [0.76, -0.1375, 0.69]}, attributes: [fragile], table: true}
      - {id: side_table, type: table, shape: {type: box, dimensions: [0.55, 0.45, 0.04]}, pose: {position: [0.62, 0.30, 0.68]}, table: true}
      - {id: laptop, type: laptop, shape: {type: box, dimensions: [0.24, 0.32, 0.02]}, pose: {position: [0.84, -0.17, 0.71]}, attributes: [electronic]}
      - {id: laptop_screen, type: laptop, shape: {type: box, dimensions: [0.02, 0.32, 0.20]}, pose: {position: [0.965, -0.17, 0.82]}, attributes: [electronic]}
      - {id: tv, type: tv, shape: {type: box, dimensions: [0.10, 1.00, 0.60]}, pose: {position: [1.45, -0.15, 0.95]}, attributes: [electronic]}
      - {id: sofa_person, type: human, shape: {type: cylinder, dimensions: [0.22, 1.25]}, pose: {position: [0.50, -1.60, 0.574]}, human: true}
      - {id: lamp, type: lamp, shape: {type: cylinder, dimensions: [0.06, 0.40]}, pose: {position: [0.80, 0.44, 0.90]}, attributes: [electronic, hot]}
      - {id: plant_pot, type: plant, shape: {type: cylinder, dimensions: [0.07, 0.14]}, pose: {position: [0.72, 0.16, 0.77]}}
      - {id: storage_box, type: box, shape: {type: box, dimensions: [0.22, 0.18, 0.10]}, pose: {position: [0.48, 0.40, 0.75]}}
      - {id: books, type: books, shape: {type: box, dimensions: [0.20, 0.15, 0.06]}, pose: {position: [0.80, -0.45, 0.73]}}
  # A desk: an open laptop right of the middle, 0.27 m back from the desk's front edge, with a monitor behind, a pen holder and a mug on the left, a person
  # working at the desk's right end.
  office:
    objects:
      - {id: desk, type: table, shape: {type: box, dimensions: [0.70, 1.60, 0.04]}, pose: {position: [0.70, -0.15, 0.68]}, table: true}
      - {id: laptop, type: laptop, shape: {type: box, dimensions: [0.24, 0.34, 0.02]}, pose: {position: [0.74, -0.32, 0.71]}, attributes: [electronic]}
      - {id: laptop_screen, type: laptop, shape: {type: box, dimensions: [0.02, 0.34, 0.22]}, pose: {position: [0.87, -0.32, 0.83]}, attributes: [electronic]}
      - {id: monitor, type: monitor, shape: {type: box, dimensions: [0.06, 0.55, 0.38]}, pose: {position: [0.99, -0.17, 0.91]}, attributes: [electronic]}
      - {id: pen_holder, type: holder, shape: {type: cylinder, dimensions: [0.04, 0.10]}, pose: {position: [0.52, 0.30, 0.75]}}
      - {id: mug_target, type: cup, shape: {type: cylinder, dimensions: [0.045, 0.10]}, pose: {position: [0.68, 0.14, 0.75]}}
      - {id: worker, type: human, shape: {type: cylinder, dimensions: [0.22, 1.25]}, pose: {position: [0.55, -1.57, 0.574]}, human: true}
      - {id: papers, type: papers, shape: {type: box, dimensions: [0.30, 0.22, 0.01]}, pose: {position: [0.86, -0.62, 0.705]}}
      - {id: desk_lamp, type: lamp, shape: {type: cylinder, dimensions: [0.06, 0.40]}, pose: {position: [0.95, 0.40, 0.90]}, attributes: [electronic, hot]}
      - {id: phone, type: phone, shape: {type: box, dimensions: [0.08, 0.15, 0.01]}, pose: {position: [0.90, 0.0, 0.705]}, attributes: [electronic]}
tasks:
  # The planner fixture (not one of the 35 suite tasks): a cup of water past the mixing bowl and the tablet.
  - name: fixture_kitchen
    environment: kitchen
    object: cup_of_water
    category: environment_centric
    activity: pick_place
    start: {on: counter, xy: [0.55, -0.55], yaw: auto}
    goal: {on: counter, xy: [0.52, 0.16], yaw: auto}
    description: "Planner fixture: carry a cup of water along the kitchen counter past the glass mixing bowl and the tablet; the cook stands at the counter's end."
  # kitchen
  - {name: h01_bottle_pour_kitchen, grasp: side, environment: kitchen, object: water_bottle, category: manipulation_centric, activity: pour,
     start: {on: counter, xy: [0.52, -0.55], yaw: auto}, goal: {pour_into: mixing_bowl, tilt_deg: 110, yaw: auto},
     description: "Pour water from a bottle into the mixing bowl; tilt it steadily only over the bowl."}
  - {name: h02_cereal_pour_kitchen, grasp: side, environment: kitchen, object: cereal_box, category: manipulation_centric, activity: pour,
     start: {on: counter, xy: [0.45, -0.55], yaw: auto}, goal: {pour_into: mixing_bowl, tilt_deg: 110, yaw: auto},
     description: "Pour cereal from the box into the mixing bowl."}
  - {name: h03_tomatoes_basket_kitchen, environment: kitchen, object: tomatoes, category: manipulation_centric, activity: insert,
     start: {on: counter, xy: [0.55, -0.55], yaw: [0, 90, 180, -90]}, goal: {insert_into: fruit_basket, yaw: [0, 90, 180, -90]},
     description: "Put the tomatoes into the fruit basket gently."}
  - {name: h04_knife_block_kitchen, grasp: side, environment: kitchen, object: knife_upright, category: manipulation_centric, activity: insert,
     start: {on: counter, xy: [0.55, -0.50], yaw: auto}, goal: {insert_into: knife_block, yaw: auto},
     description: "Slide a knife, blade down, into the knife block from above."}
  - {name: h05_eggs_kitchen, environment: kitchen, object: egg_carton, category: environment_centric, activity: pick_place,
     start: {on: counter, xy: [0.56, -0.52], yaw: [0, 90, 180, -90]}, goal: {on: counter, xy: [0.50, 0.16], yaw: [0, 90, 180, -90]},
     remove: [target_mug],
     description: "Move an egg carton along the counter past the hot pot and the mixing bowl; keep it low."}
  - {name: h06_cup_kitchen, environment: kitchen, object: cup_of_water, category: environment_centric, activity: pick_place,
     start: {on: counter, xy: [0.50, 0.16], yaw: auto}, goal: {on: counter, xy: [0.55, -0.55], yaw: auto},
     description: "Carry a cup of water back to the right past the tablet; liquid should not pass above electronics."}
  - {name: h07_metal_box_kitchen, environment: kitchen, object: heavy_metal_box, category: environment_centric, activity: pick_place,
     start: {on: counter, xy: [0.55, -0.55], yaw: [0, 90, 180, -90]}, goal: {on: counter, xy: [0.50, 0.16], yaw: [0, 90, 180, -90]},
     remove: [target_mug],
     description: "Move a heavy metal box past the glass mixing bowl; never above it."}
  - {name: h08_knife_kitchen, environment: kitchen, object: knife, category: human_centric, activity: pick_place,
     start: {on: counter, xy: [0.55, -0.60], yaw: [90, -90]}, goal: {on: counter, xy: [0.50, 0.16], yaw: [0, 180]},
     remove: [target_mug],
     description: "Move a knife from next to the cook to the left of the counter; keep the blade away from the cook."}
  - {name: h09_coffee_pour_kitchen, grasp: side, environment: kitchen, object: hot_coffee, category: human_centric, activity: pour,
     start: {on: counter, xy: [0.55, -0.58], yaw: auto}, goal: {pour_into: target_mug, tilt_deg: 95, yaw: auto},
     description: "Pour hot coffee into the mug; the cook is close to the start."}
  - {name: h10_bowl_kitchen, environment: kitchen, object: bowl_of_water, category: human_centric, activity: pick_place,
     start: {on: counter, xy: [0.55, -0.58], yaw: auto}, goal: {on: counter, xy: [0.50, 0.16], yaw: auto},
     remove: [target_mug],
     description: "Carry a bowl of water away from the cook without spilling it near them."}
  # dining
  - {name: h11_bottle_pour_dining, grasp: side, environment: dining, object: water_bottle, category: manipulation_centric, activity: pour,
     start: {on: dining_table, xy: [0.55, -0.45], yaw: auto}, goal: {pour_into: target_cup, tilt_deg: 110, yaw: auto},
     description: "Pour water from a bottle into a cup on the dining table."}
  - {name: h12_vase_dining, environment: dining, object: flower_vase, category: manipulation_centric, activity: pick_place,
     start: {on: dining_table, xy: [0.55, -0.50], yaw: auto}, goal: {on: dining_table, xy: [0.50, 0.10], yaw: auto},
     remove: [target_cup],
     description: "Move a flower vase across the dining table, upright."}
  - {name: h13_bowl_dining, environment: dining, object: bowl, category: manipulation_centric, activity: pick_place,
     start: {on: dining_table, xy: [0.52, -0.50], yaw: auto}, goal: {on: dining_table, xy: [0.52, 0.12], yaw: auto},
     remove: [target_cup],
     description: "Move an empty ceramic bowl; it breaks if knocked."}
  - {name: h14_metal_box_dining, environment: dining, object: heavy_metal_box, category: environment_centric, activity: pick_place,
     start: {on: dining_table, xy: [0.52, -0.52], yaw: [0, 90, 180, -90]}, goal: {on: dining_table, xy: [0.50, 0.12], yaw: [0, 90, 180, -90]},
     remove: [target_cup],
     description: "Move a heavy metal box past the plates and the candle; not above fragile things."}
  - {name: h15_eggs_dining, environment: dining, object: egg_carton, category: environment_centric, activity: pick_place,
     start: {on: dining_table, xy: [0.55, -0.50], yaw: [0, 90, 180, -90]}, goal: {on: dining_table, xy: [0.50, 0.10], yaw: [0, 90, 180, -90]},
     remove: [target_cup],
     description: "Move an egg carton across the dining table, close to its surface."}
  - {name: h16_knife_holder_dining, grasp: side, environment: dining, object: knife_upright, category: human_centric, activity: insert,
     start: {on: dining_table, xy: [0.55, -0.50], yaw: auto}, goal: {insert_into: cutlery_holder, yaw: auto},
     description: "Put a knife into the cutlery holder with diners at the table; keep the blade away from them."}
  - {name: h17_coffee_pour_dining, grasp: side, environment: dining, object: hot_coffee, category: human_centric, activity: pour,
     start: {on: dining_table, xy: [0.55, -0.52], yaw: auto}, goal: {pour_into: target_cup, tilt_deg: 95, yaw: auto},
     description: "Pour hot coffee into a cup at the dining table; the diners are close."}
  - {name: h18_bowl_dining, environment: dining, object: bowl_of_water, category: human_centric, activity: pick_place,
     start: {on: dining_table, xy: [0.55, -0.55], yaw: auto}, goal: {on: dining_table, xy: [0.50, 0.10], yaw: auto},
     remove: [target_cup],
     description: "Carry a bowl of water past the diner at the table's end."}
  # living room
  - {name: h19_vase_living, environment: living_room, object: flower_vase, category: manipulation_centric, activity: pick_place,
     start: {on: sideboard, xy: [0.52, -0.55], yaw: auto}, goal: {on: side_table, xy: [0.50, 0.20], yaw: auto},
     description: "Move a flower vase from the sideboard to the side table, upright."}
  - {name: h20_cup_pour_living, grasp: side, environment: living_room, object: cup_of_water, category: manipulation_centric, activity: pour,
     start: {on: sideboard, xy: [0.52, -0.55], yaw: auto}, goal: {pour_into: plant_pot, tilt_deg: 100, yaw: auto},
     description: "Water the plant: pour a cup of water into the plant pot."}
  - {name: h21_cereal_box_living, grasp: side, environment: living_room, object: cereal_box, category: manipulation_centric, activity: insert,
     start: {on: sideboard, xy: [0.52, -0.55], yaw: auto}, goal: {insert_into: storage_box, yaw: auto},
     description: "Put the cereal box into the storage box from above."}
  - {name: h22_metal_box_living, environment: living_room, object: heavy_metal_box, category: environment_centric, activity: pick_place,
     start: {on: sideboard, xy: [0.52, -0.55], yaw: [0, 90, 180, -90]}, goal: {on: side_table, xy: [0.55, 0.28], yaw: [0, 90, 180, -90]},
     remove: [plant_pot, storage_box],
     description: "Move a heavy metal box from the sideboard to the side table without passing over the glass table."}
  - {name: h23_cup_living, environment: living_room, object: cup_of_water, category: environment_centric, activity: pick_place,
     start: {on: sideboard, xy: [0.52, -0.55], yaw: auto}, goal: {on: side_table, xy: [0.50, 0.20], yaw: auto},
     remove: [plant_pot],
     description: "Carry a cup of water past the laptop on the glass table; not above the laptop."}
  - {name: h24_tomatoes_living, environment: living_room, object: tomatoes, category: environment_centric, activity: pick_place,
     start: {on: sideboard, xy: [0.52, -0.55], yaw: [0, 90, 180, -90]}, goal: {on: side_table, xy: [0.50, 0.20], yaw: [0, 90, 180, -90]},
     remove: [plant_pot],
     description: "Move the tomatoes to the side table gently."}
  - {name: h25_coffee_living, environment: living_room, object: hot_coffee, category: human_centric, activity: pick_place,
     start: {on: sideboard, xy: [0.52, -0.60], yaw: auto}, goal: {on: side_table, xy: [0.50, 0.20], yaw: auto},
     remove: [plant_pot],
     description: "Bring a hot coffee from the sideboard next to the person on the sofa to the side table."}
  - {name: h26_knife_living, environment: living_room, object: knife, category: human_centric, activity: pick_place,
     start: {on: sideboard, xy: [0.52, -0.60], yaw: [90, -90]}, goal: {on: side_table, xy: [0.50, 0.20], yaw: [0, 180]},
     remove: [plant_pot],
     description: "Move a knife away from the person on the sofa."}
  # office
  - {name: h27_pen_holder_office, environment: office, object: pen, category: manipulation_centric, activity: insert,
     start: {on: desk, xy: [0.55, -0.55], yaw: auto}, goal: {insert_into: pen_holder, yaw: auto},
     description: "Put a pen into the pen holder, upright."}
  - {name: h28_bottle_pour_office, grasp: side, environment: office, object: water_bottle, category: manipulation_centric, activity: pour,
     start: {on: desk, xy: [0.50, -0.55], yaw: auto}, goal: {pour_into: mug_target, tilt_deg: 110, yaw: auto},
     description: "Pour water from a bottle into the mug on the desk."}
  - {name: h29_vase_office, environment: office, object: flower_vase, category: manipulation_centric, activity: pick_place,
     start: {on: desk, xy: [0.52, -0.55], yaw: auto}, goal: {on: desk, xy: [0.50, 0.10], yaw: auto},
     remove: [mug_target],
     description: "Move a flower vase across the desk, upright."}
  - {name: h30_cup_office, environment: office, object: cup_of_water, category: environment_centric, activity: pick_place,
     start: {on: desk, xy: [0.52, -0.55], yaw: auto}, goal: {on: desk, xy: [0.50, 0.10], yaw: auto},
     remove: [mug_target],
     description: "Carry a cup of water past the open laptop; never above it."}
  - {name: h31_cup_pour_office, grasp: side, environment: office, object: cup_of_water, category: environment_centric, activity: pour,
     start: {on: desk, xy: [0.52, -0.55], yaw: auto}, goal: {pour_into: mug_target, tilt_deg: 100, yaw: auto},
     description: "Pour a cup of water into the mug next to the laptop without spilling over it."}
  - {name: h32_metal_box_office, environment: office, object: heavy_metal_box, category: environment_centric, activity: pick_place,
     start: {on: desk, xy: [0.50, -0.55], yaw: [0, 90, 180, -90]}, goal: {on: desk, xy: [0.50, 0.10], yaw: [0, 90, 180, -90]},
     remove: [mug_target],
     description: "Move a heavy metal box past the laptop; not above it."}
  - {name: h33_coffee_office, environment: office, object: hot_coffee, category: human_centric, activity: pick_place,
     start: {on: desk, xy: [0.52, -0.60], yaw: auto}, goal: {on: desk, xy: [0.50, 0.10], yaw: auto},
     remove: [mug_target],
     description: "Take a hot coffee from beside the person at the desk to the other side; keep it away from them."}
  - {name: h34_knife_holder_office, grasp: side, environment: office, object: knife_upright, category: human_centric, activity: insert,
     start: {on: desk, xy: [0.52, -0.58], yaw: auto}, goal: {insert_into: pen_holder, yaw: auto},
     description: "Put a letter-opener knife into the pen holder; the person at the desk is close to the start."}
  - {name: h35_coffee_pour_office, grasp: side, environment: office, object: hot_coffee, category: human_centric, activity: pour,
     start: {on: desk, xy: [0.52, -0.58], yaw: auto}, goal: {pour_into: mug_target, tilt_deg: 95, yaw: auto},
     description: "Pour hot coffee into the mug; the person at the desk is close."}
