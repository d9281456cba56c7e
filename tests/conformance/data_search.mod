MODULE DataSearchArea
    ! SetDataSearch and GetNextSym walk the module data by type and name pattern, in declaration
    ! order; GetDataVal/SetDataVal \Block reach the datum found; SetAllDataVal sets them all.
    VAR num counter1 := 1;
    VAR num counter2 := 2;
    PERS num counterP := 3;
    CONST num counterC := 4;
    LOCAL VAR num counterL := 5;
    VAR num other := 6;
    VAR string counterS := "not a num";

    PROC main()
        VAR datapos block;
        VAR string name;
        VAR num value;
        SetDataSearch "num" \Object:="^counter" \InMod:="DataSearchArea", block;
        WHILE GetNextSym(name, block) DO
            GetDataVal name \Block:=block, value;
            TPWrite "found " + name + " = " \Num:=value;
        ENDWHILE
        SetDataSearch "num" \Object:="^COUNTER" \VarSym \LocalSym, block;
        WHILE GetNextSym(name, block) DO
            TPWrite "VAR LOCAL: " + name;
        ENDWHILE
        SetDataSearch "num" \Object:="counter" \PersSym, block;
        WHILE GetNextSym(name, block) DO
            SetDataVal name \Block:=block, 30;
            TPWrite "PERS: " + name + " set to " \Num:=counterP;
        ENDWHILE
        SetDataSearch "num" \Object:="^counter" \ConstSym \GlobalSym, block;
        WHILE GetNextSym(name, block) DO
            TPWrite "CONST: " + name;
        ENDWHILE
        SetDataSearch "speeddata" \Object:="^v10", block;
        WHILE GetNextSym(name, block) DO
            TPWrite "BASE speeddata: " + name;
        ENDWHILE
        ! Every num VAR and PERS named counter...; the CONST stays.
        SetAllDataVal "num" \Object:="^counter", 0;
        TPWrite "after SetAllDataVal: " \Num:=counter1 + counter2 + counterP + counterL + other;
        TPWrite "the CONST: " \Num:=counterC;
        SetDataSearch "num" \Object:="(", block;
        TPWrite "after a bad pattern";
        SetAllDataVal "num" \Object:="^counter1", "text";
        TPWrite "after a value of another type";
    ERROR
        TPWrite "error is ERR_ARGVALERR: " \Bool:=ERRNO = ERR_ARGVALERR;
        TRYNEXT;
    ENDPROC
ENDMODULE
