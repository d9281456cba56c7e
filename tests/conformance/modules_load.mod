MODULE ModulesLoadArea
    ! Program modules loaded at run time from the controller's file system: the program writes
    ! a module, loads it, calls its routines late-bound, reads and writes its data by name,
    ! unloads it (with \Save writing its PERS values back), and loads a second module with the
    ! same routine names; StartLoad/WaitLoad with \UnloadPath swaps one for the other.
    VAR iodev f;
    VAR num n;
    VAR loadsession session;
    VAR string line;

    PROC write_part(string file, string modname, num count)
        Open "HOME:/parts" \File:=file, f \Write;
        Write f, "MODULE " + modname;
        Write f, "    VAR num count := " + NumToStr(count, 0) + ";";
        Write f, "    PERS num runs := 0;";
        Write f, "    PROC part_run()";
        Write f, "        count := count + 1;";
        Write f, "        runs := runs + 1;";
        Write f, "        TPWrite """ + modname + " run, count " + """ \\Num:=count;";
        Write f, "    ENDPROC";
        Write f, "    PROC part_1()";
        Write f, "        TPWrite ""part_1 of " + modname + " uses main's total "" \\Num:=total;";
        Write f, "    ENDPROC";
        Write f, "ENDMODULE";
        Close f;
    ENDPROC

    VAR num total := 42;

    PROC main()
        MakeDir "HOME:/parts";
        write_part "a.mod", "PartA", 5;
        write_part "b.mod", "PartB", 100;
        TPWrite "PartA exists before: " \Bool:=ModExist("PartA");
        Load \Dynamic, "HOME:/parts" \File:="a.mod";
        TPWrite "PartA exists after: " \Bool:=ModExist("PartA");
        TPWrite "own module exists: " \Bool:=ModExist("modulesloadarea");
        %"part_run"%;
        %"part_run"%;
        CallByVar "part_", 1;
        GetDataVal "count", n;
        TPWrite "count by name " \Num:=n;
        SetDataVal "count", 20;
        %"part_run"%;
        TPWrite "loaded at (s since 1970) " \Num:=ModTime("PartA") - ModTime("ModulesLoadArea");
        UnLoad \Save, "HOME:/parts/a.mod";
        TPWrite "PartA exists after UnLoad: " \Bool:=ModExist("PartA");
        Open "HOME:/parts/a.mod", f \Read;
        line := ReadStr(f);
        line := ReadStr(f);
        line := ReadStr(f);
        TPWrite "saved: " + line;
        Close f;
        %"part_run"%;
        TPWrite "not reached";
    ERROR
        IF ERRNO = ERR_REFUNKPRC THEN
            TPWrite "after UnLoad: ERR_REFUNKPRC";
            load_again;
            RETURN;
        ENDIF
    ENDPROC

    PROC load_again()
        ! The saved module starts from its saved PERS value; its VAR starts again.
        Load "HOME:/parts/a.mod";
        %"part_run"%;
        GetDataVal "runs", n;
        TPWrite "runs after the saved 3 " \Num:=n;
        ! Swap PartA for PartB: the same routine names now reach PartB.
        StartLoad "HOME:/parts/b.mod", session;
        WaitLoad \UnloadPath:="HOME:/parts/a.mod", session;
        TPWrite "PartA exists: " \Bool:=ModExist("PartA");
        TPWrite "PartB exists: " \Bool:=ModExist("PartB");
        %"part_run"%;
        EraseModule "PartB";
        TPWrite "PartB exists after EraseModule: " \Bool:=ModExist("PartB");
    ENDPROC
ENDMODULE
