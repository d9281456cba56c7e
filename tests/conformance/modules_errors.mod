MODULE ModulesErrorsArea
    ! The errors of loading and unloading modules, each caught by the ERROR handler and shown
    ! with its message: a missing file, syntax and link errors, a module loaded twice, unloading
    ! what was not loaded, a module unloading itself while it runs, a module another one uses,
    ! \ErrIfChanged, load sessions, and unknown module names.
    VAR iodev f;
    VAR loadsession s1;
    VAR num t;

    ! Writes a module file line by line (a RAPID string holds at most 80 characters).
    PROC put(string file, string l1, \string l2, \string l3, \string l4, \string l5, \string l6, \string l7, \string l8, \string l9)
        Open "HOME:/" + file, f \Write;
        Write f, l1;
        IF Present(l2) Write f, l2;
        IF Present(l3) Write f, l3;
        IF Present(l4) Write f, l4;
        IF Present(l5) Write f, l5;
        IF Present(l6) Write f, l6;
        IF Present(l7) Write f, l7;
        IF Present(l8) Write f, l8;
        IF Present(l9) Write f, l9;
        Close f;
    ENDPROC

    PROC try(num k)
        TEST k
        CASE 1:
            Load "HOME:/missing.mod";
        CASE 2:
            put "broken.mod", "MODULE Broken" \l2:="PROC p()" \l3:="x := ;" \l4:="ENDPROC" \l5:="ENDMODULE";
            Load "HOME:/broken.mod";
        CASE 3:
            put "unres.mod", "MODULE Unres" \l2:="PROC p()" \l3:="no_such_routine;" \l4:="ENDPROC" \l5:="ENDMODULE";
            Load "HOME:/unres.mod" \CheckRef;
        CASE 4:
            put "self.mod", "MODULE ModulesErrorsArea" \l2:="ENDMODULE";
            Load "HOME:/self.mod";
        CASE 5:
            put "lib.mod", "MODULE Lib" \l2:="PERS num level := 1;" \l3:="PROC lib_hello()" \l4:="TPWrite ""lib"";" \l5:="ENDPROC" \l6:="PROC lib_quit()" \l7:="UnLoad ""HOME:/lib.mod"";" \l8:="ENDPROC" \l9:="ENDMODULE";
            Load "HOME:/lib.mod";
            Load "HOME:/lib.mod";
        CASE 6:
            UnLoad "HOME:/never.mod";
        CASE 7:
            %"lib_quit"%;
        CASE 8:
            put "user.mod", "MODULE User" \l2:="PROC user_go()" \l3:="lib_hello;" \l4:="ENDPROC" \l5:="ENDMODULE";
            Load "HOME:/user.mod";
            %"user_go"%;
            UnLoad "HOME:/lib.mod";
        CASE 9:
            UnLoad "HOME:/user.mod";
            SetDataVal "level", 2;
            UnLoad \ErrIfChanged, "HOME:/lib.mod";
        CASE 10:
            WaitLoad s1;
        CASE 11:
            StartLoad "HOME:/user.mod", s1;
            StartLoad "HOME:/user.mod", s1;
        CASE 12:
            t := ModTime("NoSuchModule");
        CASE 13:
            EraseModule "NoSuchModule";
        CASE 14:
            put "extra.mod", "MODULE Extra" \l2:="VAR num x;" \l3:="ENDMODULE";
            Load "HOME:/extra.mod";
            TPWrite "Extra loaded: " \Bool:=ModExist("Extra");
        ENDTEST
        TPWrite "step " \Num:=k;
    ERROR
        TPWrite "step " \Num:=k;
        TPWrite "  ERRNO " + ErrName(ERRNO);
        RETURN;
    ENDPROC

    FUNC string ErrName(num e)
        TEST e
        CASE ERR_FILNOTFND:
            RETURN "ERR_FILNOTFND";
        CASE ERR_SYNTAX:
            RETURN "ERR_SYNTAX";
        CASE ERR_LINKREF:
            RETURN "ERR_LINKREF";
        CASE ERR_LOADED:
            RETURN "ERR_LOADED";
        CASE ERR_UNLOAD:
            RETURN "ERR_UNLOAD";
        CASE ERR_NOTSAVED:
            RETURN "ERR_NOTSAVED";
        CASE ERR_LOADNO_NOUSE:
            RETURN "ERR_LOADNO_NOUSE";
        CASE ERR_LOADNO_INUSE:
            RETURN "ERR_LOADNO_INUSE";
        CASE ERR_MODULE:
            RETURN "ERR_MODULE";
        ENDTEST
        RETURN "other " + NumToStr(e, 0);
    ENDFUNC

    PROC main()
        FOR i FROM 1 TO 14 DO
            try i;
        ENDFOR
    ENDPROC
ENDMODULE
