<map><resolution>0.1</resolution><width>1</width><height>1</height></map>
