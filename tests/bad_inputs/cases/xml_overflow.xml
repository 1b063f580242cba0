<map><resolution>0.1</resolution><width>3000000000</width><height>1</height><grid></grid></map>
