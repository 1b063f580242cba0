<map><resolution>0.1</resolution><width>100000</width><height>100000</height><grid></grid></map>
