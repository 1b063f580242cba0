<tasks><task id="4294967296"><start pos_x="0" pos_y="0" q_z="0" q_w="1"/><goal pos_x="1" pos_y="1" q_z="0" q_w="1"/></task></tasks>
