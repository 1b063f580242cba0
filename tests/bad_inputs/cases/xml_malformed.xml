<map><width>3</map>
